#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the libFuzzer targets (fuzz/, clang + ASan + UBSan, tree build-fuzz/) and runs each
# for a bounded time, one after the other (CI: 60 s each; longer by hand).
#   tools/fuzz.sh [SECONDS_PER_TARGET] [EXTRA LIBFUZZER FLAGS...]
#   e.g. tools/fuzz.sh 600 -fork=1 -ignore_crashes=1   # keep going after a finding
#   tools/fuzz.sh 0 builds only.
# Seeds: scenarios/*.json and tests/data/fuzz/ (saved findings); the growing corpus is kept in
# build-fuzz/corpus/<target>/. A crash, an undocumented exception, a sanitizer report, a hang
# longer than FUZZ_TIMEOUT seconds (default 10) or > 2 GB RSS is saved to
# fuzz-findings/<target>-* and makes this script exit 1 after all targets ran.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
source tools/sanitizer_env.sh
ARMBENCH_BUILD_DIR=build-fuzz ARMBENCH_BUILD_TYPE=RelWithDebInfo \
  ARMBENCH_EXTRA_PACKAGES="clang libclang-rt-14-dev" \
  ARMBENCH_CMAKE_ARGS="-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DARMBENCH_SANITIZE=address,undefined -DARMBENCH_FUZZ=ON" \
  ARMBENCH_BUILD_TARGETS="fuzz_scenario fuzz_run fuzz_dict" bash tools/setup.sh

if [ "$seconds" = 0 ]; then exit 0; fi

dict=build-fuzz/scenario.dict
build-fuzz/fuzz/fuzz_dict >"$dict"
mkdir -p fuzz-findings
seeds=(scenarios)
if [ -d tests/data/fuzz ]; then seeds+=(tests/data/fuzz); fi
status=0
for target in fuzz_scenario fuzz_run; do
  corpus=build-fuzz/corpus/$target
  mkdir -p "$corpus"
  echo "fuzz: $target for ${seconds} s" >&2
  if ! build-fuzz/fuzz/$target -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-10}" \
    -rss_limit_mb=2048 -dict="$dict" -artifact_prefix="fuzz-findings/$target-" \
    -print_final_stats=1 "$@" "$corpus" "${seeds[@]}" \
    >"build-fuzz/$target.log" 2>&1; then
    status=1
    echo "fuzz: $target FOUND A PROBLEM; log build-fuzz/$target.log:" >&2
    grep -E "ERROR|fuzz: |SUMMARY|Test unit written" "build-fuzz/$target.log" | head -20 >&2
  fi
  grep -E "^stat::number_of_executed_units|^#[0-9]+.*DONE" "build-fuzz/$target.log" >&2 || true
done
exit $status
