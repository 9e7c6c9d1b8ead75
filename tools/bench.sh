#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds and runs every Google Benchmark in bench/ (Release). Extra arguments go to each
# binary, e.g. tools/bench.sh --benchmark_filter=Runner.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
for b in build/bench/bench_*; do
  [ -x "$b" ] || continue
  echo "=== $b"
  "$b" "$@"
done
