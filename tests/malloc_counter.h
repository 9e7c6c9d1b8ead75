// SPDX-License-Identifier: MIT
// A process-wide malloc counter for allocation tests: every malloc, calloc and realloc of the
// process, including operator new and MuJoCo's allocations, is counted while g_count_mallocs
// is set. Include from exactly one source file of a test binary.
//  - Plain builds (glibc): malloc, calloc and realloc are replaced and forward to glibc.
//  - AddressSanitizer builds own malloc, so replacing it is not possible there; the sanitizer
//    allocator's own hook, called on every allocation it serves, counts instead.
#pragma once

#include <atomic>
#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define ARMBENCH_MALLOC_COUNTER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ARMBENCH_MALLOC_COUNTER_ASAN 1
#endif
#endif

#ifdef ARMBENCH_MALLOC_COUNTER_ASAN
// From <sanitizer/allocator_interface.h> (compiler-rt; GCC's libasan exports it too, but
// Debian's gcc-12 ships no sanitizer headers): runs the hooks on every allocation it serves.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             size_t),
                                                         void (*free_hook)(const volatile void*));
#endif

inline namespace malloc_counter {
std::atomic<bool> g_count_mallocs{false};
std::atomic<long> g_mallocs{0};

inline void CountMalloc() {
  if (g_count_mallocs.load(std::memory_order_relaxed)) g_mallocs.fetch_add(1);
}
}  // namespace malloc_counter

#ifdef ARMBENCH_MALLOC_COUNTER_ASAN
inline namespace malloc_counter {
// Installed before main() by a static initialiser; the hooks must not allocate.
const bool g_hooks_installed = [] {
  __sanitizer_install_malloc_and_free_hooks([](const volatile void*, size_t) { CountMalloc(); },
                                            [](const volatile void*) {});
  return true;
}();
}  // namespace malloc_counter
#else
extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* malloc(size_t size) {
  CountMalloc();
  return __libc_malloc(size);
}
void* calloc(size_t n, size_t size) {
  CountMalloc();
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t size) {
  CountMalloc();
  return __libc_realloc(p, size);
}
}
#endif
