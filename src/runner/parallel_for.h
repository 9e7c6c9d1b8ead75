// SPDX-License-Identifier: MIT
// fn(0..count-1) on `jobs` threads (the calling thread is one of them); results are written by
// index, so they do not depend on the thread count. The first exception by index is rethrown
// after every task has ended. ParallelForWorkers also hands fn the worker running the task
// (0..Workers(count, jobs)-1; 0 is the calling thread), for state a worker reuses from task to
// task.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace armbench {

// The number of threads ParallelFor runs on.
inline int Workers(size_t count, int jobs) {
  return std::max(1, std::min<int>(jobs, static_cast<int>(count)));
}

template <class Fn>
void ParallelForWorkers(size_t count, int jobs, const Fn& fn) {
  std::atomic<size_t> next{0};
  std::vector<std::exception_ptr> errors(count);
  auto worker = [&](int w) {
    for (size_t i; (i = next.fetch_add(1)) < count;) {
      try {
        fn(i, w);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const int workers = Workers(count, jobs);
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(worker, w);
  worker(0);
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

template <class Fn>
void ParallelFor(size_t count, int jobs, const Fn& fn) {
  ParallelForWorkers(count, jobs, [&](size_t i, int) { fn(i); });
}

}  // namespace armbench
