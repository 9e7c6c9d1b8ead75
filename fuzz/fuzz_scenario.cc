// SPDX-License-Identifier: MIT
// libFuzzer target: scenario parsing and validation from bytes (see ValidateTarget).
#include "fuzz_harness.h"
#define ARMBENCH_FUZZ_TARGET armbench::fuzz::ValidateTarget
#include "fuzz_main.h"
