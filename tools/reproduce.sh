#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The main job: set up and build, then run both studies in their honest forms, printing each
# study's tables and claims ledgers. The observer study's headline is Table 2 over 32 seeds
# (paired replicates, 95 % intervals, three-valued verdicts), for both regimes; the one-seed run
# stays as the series behind Figs. 2-4, with its round-off check. The controller study's
# headline is the five controllers on 100 random setpoint draws (arm3_random_setpoints) beside
# the paper's own runs. Every other scenario in scenarios/ runs as committed.
# Results land in results/runs/<name>/ (each with report.html, figures/ and tables/ of CSV and
# LaTeX), the five-controller clip in results/clips/arm3_all.mp4, and results/report/index.html
# lists each result once under its study with its verdicts. Extra arguments go to every run.
set -euo pipefail
cd "$(dirname "$0")/.."
# Only the program: the tests and benchmarks are tools/test.sh's, so a fresh machine builds
# far less for the main job.
ARMBENCH_BUILD_TARGETS=armbench bash tools/setup.sh
jobs=$(nproc 2>/dev/null || echo 2)
status=0
seeds=32  # the observer study's replicates (about 4 s each on 2 cores)
run() {  # run <out name> <scenario> [arguments...]
  local out=$1 s=$2
  shift 2
  echo "=== $out ($s $*)"
  build/armbench run "$s" --out "results/runs/$out" --jobs "$jobs" --plots "$@" "${extra[@]}" ||
    status=$?
}
extra=("$@")
headline=(er3_table2 er3_table2_paper_regime er3_table2_one_seed er3_table2_roundoff
          arm3_random_setpoints arm3_all)
run er3_table2 scenarios/er3_table2.json --seeds "$seeds" --set "description=Observer paper, \
Table 2 over $seeds seeds (the headline): STSMO (eq. 5) vs linear observer (eq. 40), plus the \
generalized-momentum observer, on paired replicates of the ER3 run (seed k = replicate k); every \
cell with its 95 % interval, claims T1-T4 three-valued. Encoder-grade sensor, see \
docs/observer-study.md."
run er3_table2_paper_regime scenarios/er3_table2_paper_regime.json --seeds "$seeds" \
  --set "description=Observer paper, Table 2 over $seeds seeds in the paper's regime (sensor \
noise fitted by armbench calibrate): the same claims T1-T4 with 95 % intervals."
run er3_table2_one_seed scenarios/er3_table2.json --set "description=Observer paper, Table 2 \
on ONE seed (seed 1), a point estimate: the time series behind Figs. 2-4 (whole run, error \
histograms, velocity estimate). The verdicts are er3_table2's, over $seeds seeds."
# The round-off check of the one-seed Table 2 (docs/observer-study.md, 'How much of it is round-off').
run er3_table2_roundoff scenarios/er3_table2.json --set roundoff_check.runs=8 \
  --set "description=Round-off check of the one-seed Table 2: 8 copies of seed 1 with the \
initial angles offset by a seeded tiny amount; each cell's largest deviation is a lower bound \
on its round-off sensitivity."
for s in scenarios/*.json; do
  name=$(basename "$s" .json)
  case " ${headline[*]} " in *" $name "*) continue ;; esac
  run "$name" "$s"
done
run arm3_random_setpoints scenarios/arm3_random_setpoints.json
run arm3_all scenarios/arm3_all.json
mkdir -p results/clips
echo "=== clip: the five controllers of the controller study side by side, one shared camera"
build/armbench compare scenarios/arm3_all.json --size 1280x720 --camera shared \
  --video results/clips/arm3_all.mp4 --quiet "$@" >/dev/null || status=$?
echo "wrote results/clips/arm3_all.mp4"
# The five-controller study's page shows the clip; results/report/index.html links every page.
build/armbench plot results/runs/arm3_all --clip results/clips/arm3_all.mp4 --quiet || status=$?
dirs=()
for name in "${headline[@]}"; do dirs+=("results/runs/$name"); done
for s in scenarios/*.json; do dirs+=("results/runs/$(basename "$s" .json)"); done
build/armbench plot "${dirs[@]}" --index results/report --quiet || status=$?
echo "wrote results/report/index.html"
exit $status
