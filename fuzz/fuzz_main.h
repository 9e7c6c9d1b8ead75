// The libFuzzer entry points of one target body (fuzz_harness.h): an exception other than
// InputError/RunFailed prints one line and aborts, which libFuzzer reports as a crash and
// saves the input. Included by exactly one source file per fuzz target.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>

#include "core/mujoco_hooks.h"
#include "fuzz_harness.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  armbench::InstallMujocoHooks();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    ARMBENCH_FUZZ_TARGET(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: internal error (armbench would exit 1): %s\n", e.what());
    std::abort();
  }
  return 0;
}
