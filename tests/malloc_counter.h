// A process-wide malloc counter for allocation tests (glibc only): every malloc, calloc and
// realloc of the process, including operator new and MuJoCo's allocations, passes through
// here. Include from exactly one source file of a test binary.
#pragma once

#include <atomic>
#include <cstddef>

inline namespace malloc_counter {
std::atomic<bool> g_count_mallocs{false};
std::atomic<long> g_mallocs{0};
}  // namespace malloc_counter
extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* malloc(size_t size) {
  if (g_count_mallocs.load(std::memory_order_relaxed)) g_mallocs.fetch_add(1);
  return __libc_malloc(size);
}
void* calloc(size_t n, size_t size) {
  if (g_count_mallocs.load(std::memory_order_relaxed)) g_mallocs.fetch_add(1);
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t size) {
  if (g_count_mallocs.load(std::memory_order_relaxed)) g_mallocs.fetch_add(1);
  return __libc_realloc(p, size);
}
}
