// SPDX-License-Identifier: MIT
// The libFuzzer entry points of one target body (fuzz_harness.h): an exception other than
// InputError/RunFailed prints one line and aborts, which libFuzzer reports as a crash and
// saves the input. Included by exactly one source file per fuzz target.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <cstring>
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

// One mutation in four is structural (sweep axes and values, variants without observers,
// extreme numbers: fuzz_harness.h), the rest libFuzzer's own byte mutations.
extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);
extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t max_size,
                                          unsigned int seed) {
  if (seed % 4 == 0) {
    const std::string mutated = armbench::fuzz::MutateStructure(
        std::string(reinterpret_cast<const char*>(data), size), seed / 4);
    if (!mutated.empty() && mutated.size() <= max_size) {
      std::memcpy(data, mutated.data(), mutated.size());
      return mutated.size();
    }
  }
  return LLVMFuzzerMutate(data, size, max_size);
}
