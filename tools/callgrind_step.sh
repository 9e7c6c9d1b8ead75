#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Instructions per step (valgrind --tool=callgrind, independent of the machine's load) of the
# full runner step against a bare mj_step on the same model, for the scenarios of bench_step.
# Usage: tools/callgrind_step.sh   (build/bench/bench_step_instructions must be built)
set -euo pipefail
cd "$(dirname "$0")/.."
exe=build/bench/bench_step_instructions
[ -x "$exe" ] || { echo "callgrind_step: build $exe first" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
measure() {  # name model scenario sets...
  local name=$1 model=$2 scenario=$3
  shift 3
  local out="$tmp/$name.cg"
  local steps
  steps=$(valgrind --tool=callgrind --callgrind-out-file="$out" "$exe" "$model" "$scenario" "$@" \
    2>/dev/null | awk '/^steps/ {print $2}')
  callgrind_annotate --inclusive=yes "$out" 2>/dev/null | awk -v name="$name" -v steps="$steps" '
    function count(s) { gsub(",", "", s); return s + 0 }
    /armbench::BareSteps\(/ { bare = count($1) }
    /armbench::BareStepsContactFree/ { bare_free = count($1) }
    /armbench::RunnerSteps/ { runner = count($1) }
    END { printf "%-14s bare %7.0f instr/step  runner %7.0f instr/step  ratio %.2f" \
          "  (bare without collision detection %7.0f: ratio %.2f)\n",
          name, bare / steps, runner / steps, runner / bare, bare_free / steps, runner / bare_free }'
}
measure er3_table2 er3 er3_table2 duration=2
measure er3_pd_only er3 er3_table2 duration=2 'observers=[]' report=none
measure arm3_sofpd_s arm3 arm3_sim1 duration=2 'variants=[{"name":"x","set":{}}]'
