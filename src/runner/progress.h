// SPDX-License-Identifier: MIT
// The progress line of a long batch (sweep cells, ensemble replicates) on stderr, with the
// elapsed time and an estimate of the time left (ETA = elapsed / done x left, members being of
// similar cost). On a terminal one line is rewritten in place (at most 4 times a second);
// otherwise (a log, a Slurm job) a line at every 10 % of the members and at least every 30 s.
// Nothing when disabled (--quiet). Output files never depend on it.
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace armbench {

class Progress {
 public:
  // `what` names the batch (the scenario's name); `total` members.
  Progress(std::string what, size_t total, bool enabled);
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  // One member finished; safe from any thread.
  void Done();
  // A line of its own (e.g. a failed member), not overwritten by the progress line.
  void Note(const std::string& line);
  // Ends the in-place line (terminal) after the last member.
  void Finish();

 private:
  void Print(size_t done, bool final);  // under mutex_

  const std::string what_;
  const size_t total_;
  const bool enabled_, tty_;
  const std::chrono::steady_clock::time_point start_;
  std::atomic<size_t> done_{0};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_print_;
  size_t last_decile_ = 0;
  bool line_open_ = false;  // the terminal line has been started and not ended
};

}  // namespace armbench
