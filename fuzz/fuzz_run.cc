// SPDX-License-Identifier: MIT
// libFuzzer target: a short run, scenario + --set lines, duration capped (see ShortRunTarget).
#include "fuzz_harness.h"
#define ARMBENCH_FUZZ_TARGET armbench::fuzz::ShortRunTarget
#include "fuzz_main.h"
