#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds a second tree, build-fma/, with floating-point contraction (-mfma -ffp-contract=fast: a*b+c
# fused into one FMA wherever the compiler likes, so every sum is rounded differently) and runs
# the golden test on it. The golden files pin ensemble means with a tolerance of 4 standard
# errors (and noise-free figures with 1e-6 relative and chatter-level floors), so a change of
# floating-point order must pass; a real change fails (tests/studies/test_golden.cc injects one).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh  # packages; the regular tree
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="$PWD"
fi
cmake -S . -B build-fma -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="-mfma -ffp-contract=fast" \
  "${launcher[@]}" >/dev/null
jobs=$(nproc 2>/dev/null || echo 2)
cmake --build build-fma -j"$jobs" --target armbench test_studies >build-fma/build.log 2>&1 || {
  tail -40 build-fma/build.log >&2
  exit 1
}
# One case per golden manifest entry; a filter that selects none would pass vacuously, so the
# number of cases that passed is checked against the number listed.
filter='Manifest/GoldenRunMatches.*'
listed=$(build-fma/tests/test_studies --gtest_list_tests --gtest_filter="$filter" | grep -c 'ItsGoldenFile/' || true)
log=build-fma/golden.log
build-fma/tests/test_studies --gtest_filter="$filter" 2>&1 | tee "$log"
passed=$(grep -c '^\[       OK \] Manifest/GoldenRunMatches\.ItsGoldenFile/' "$log" || true)
if [ "$listed" -lt 1 ] || [ "$passed" -ne "$listed" ]; then
  echo "test_fp_variant: $passed of $listed golden cases passed under -ffp-contract=fast" >&2
  exit 1
fi
echo "test_fp_variant: all $listed golden cases passed under -mfma -ffp-contract=fast"
