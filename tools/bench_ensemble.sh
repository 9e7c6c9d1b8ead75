#!/usr/bin/env bash
# Ensemble speed (issue 8, Speed): wall time of a 32-seed Table 2 (20 s each, no time series
# written: ensembles keep metrics only) on --jobs 2, and the parallel efficiency of --jobs 2,
# T(jobs 1) / (2 T(jobs 2)), best of REPEAT runs each. Wall time depends on the machine's load:
# the load average is printed before and after, quote it with the figures.
#   tools/bench_ensemble.sh [BUILD_DIR] [SEEDS] [REPEAT]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
seeds=${2:-32}
repeat=${3:-1}
exe=$build/armbench
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

best_wall() {  # best_wall JOBS -> seconds
  local best=""
  for ((i = 0; i < repeat; ++i)); do
    local t0 t1
    t0=$(date +%s.%N)
    "$exe" run scenarios/er3_table2.json --seeds "$seeds" --jobs "$1" --quiet \
      --out "$out/j$1" --force >/dev/null
    t1=$(date +%s.%N)
    local t
    t=$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')
    if [ -z "$best" ] || awk -v t="$t" -v b="$best" 'BEGIN { exit !(t < b) }'; then best=$t; fi
  done
  echo "$best"
}

echo "load before: $(uptime)"
t2=$(best_wall 2)
t1=$(best_wall 1)
echo "load after:  $(uptime)"
printf 'er3_table2 --seeds %d: --jobs 2 %.2f s wall, --jobs 1 %.2f s wall\n' "$seeds" "$t2" "$t1"
awk -v a="$t1" -v b="$t2" -v n="$seeds" \
  'BEGIN { printf "per replicate (jobs 1): %.3f s; parallel efficiency of --jobs 2: %.2f\n", a / n, a / (2 * b) }'
