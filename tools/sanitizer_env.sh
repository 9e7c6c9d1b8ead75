# SPDX-License-Identifier: MIT
# Sourced by tools/test.sh --sanitize and tools/fuzz.sh: the run-time options of the sanitizer
# builds, exported so that ctest, every test and every armbench process a test spawns get them.
# Any report is fatal (exit code 1 from the sanitizer), so a finding fails its test.
sanitizer_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Leaks inside the system's OpenGL stack only (tools/lsan.supp says which and why).
export LSAN_OPTIONS=suppressions=$sanitizer_root/tools/lsan.supp:print_suppressions=0
