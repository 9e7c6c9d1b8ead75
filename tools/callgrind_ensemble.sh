#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Where a Monte Carlo member's instructions go (valgrind --tool=callgrind, independent of the
# machine's load): RUNS replicates of er3_table2 at 10 s, metrics only, --jobs 1, against the
# bound's run (ExecuteRun of the first replicate, its mjData included, as bench_step's
# BM_RunnerStep). Per member: the bound, the member, their ratio, and the member's instructions
# outside its steps by part. Usage: tools/callgrind_ensemble.sh [RUNS]   (default 10; about
# 15 s of callgrind per run; build/bench/bench_step_instructions must be built)
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${ARMBENCH_INSTRUCTIONS_EXE:-build/bench/bench_step_instructions}  # another build: set it
[ -x "$exe" ] || { echo "callgrind_ensemble: build $exe first" >&2; exit 2; }
runs=${1:-10}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$tmp/cg" "$exe" ensemble "$runs" er3_table2 \
  duration=10 > "$tmp/out" 2> /dev/null
steps=$(awk '/^steps/ {print $2}' "$tmp/out")
callgrind_annotate --inclusive=yes --threshold=100 "$tmp/cg" 2> /dev/null > "$tmp/incl"
python3 - "$tmp/incl" "$runs" "$steps" <<'PY'
import re, sys
path, runs, steps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
incl = {}
for line in open(path):
    m = re.match(r"\s*([\d,]+) \([^)]*\)\s+\S*?:(.*) \[", line)
    if m:
        incl.setdefault(m.group(2), int(m.group(1).replace(",", "")))
def get(pattern):  # the inclusive count of every function whose name matches, summed
    return sum(v for k, v in incl.items() if re.search(pattern, k))
bound = get(r"^armbench::RunnerSteps\(")
mc = get(r"^armbench::MonteCarlo\(")
members = get(r"^armbench::RunEnsembleBatch\(.*\)::\{lambda")
execute_all = get(r"^armbench::ExecuteRun\(armbench::PreparedRun&, armbench::ExecuteOptions const&")  # either overload
execute = execute_all - bound  # the members' ExecuteRun (the bound's run is one more call)
prepare = get(r"^armbench::PrepareRun\(") * runs / (runs + 1)  # the driver prepares one more
replicate = get(r"^armbench::ReplicateScenario\(") * runs / (runs + 1)
accumulate = get(r"::Add\(long, double const\*\)$")
analyze = get(r"^armbench::ExecuteAndAnalyze\(")
parts = [
    ("set-up: replicate scenario + PrepareRun (plugins, nominal models' mjData)", replicate + prepare),
    ("stepping: ExecuteRun without the accumulators, minus the bound", execute - accumulate - bound * runs),
    ("metric accumulation (generic metrics + the study's stream, per row)", accumulate),
    ("results: Finish, post-run hooks, json (ExecuteAndAnalyze outside ExecuteRun)", analyze - execute),
    ("rest of a member (freeing the run, progress, member bookkeeping)",
     members - prepare - replicate - analyze),
    ("after the runs: summaries, intervals, report (RunStudy outside the members)", mc - members),
]
print(f"bound's run: {bound / steps:,.0f} instructions per step ({steps} steps)")
print(f"Monte Carlo: {mc / runs / steps:,.0f} per member step; ratio {mc / runs / bound:.4f}")
print("per member beyond the bound [instructions, % of the bound]:")
for name, v in parts:
    print(f"  {v / runs:14,.0f}  {100 * v / runs / bound:6.2f}%  {name}")
PY
