#!/usr/bin/env bash
# The main job: set up and build, then run every scenario in scenarios/ (both studies), printing
# each study's table and claims ledger. Results land in results/runs/<scenario>/ (the clip's
# runs in results/compare/arm3_all/) and the five-controller clip in results/clips/arm3_all.mp4;
# every result directory gets figures/ and report.html, and results/report/index.html links them.
# Extra arguments go to every run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
jobs=$(nproc 2>/dev/null || echo 2)
status=0
for s in scenarios/*.json; do
  echo "=== $s"
  build/armbench run "$s" --jobs "$jobs" --plots "$@" || status=$?
done
# The round-off check of Table 2 (docs/observer-study.md, 'How much of it is round-off'): 8 perturbed copies.
echo "=== round-off check: scenarios/er3_table2.json with roundoff_check.runs=8"
build/armbench run scenarios/er3_table2.json --set roundoff_check.runs=8 \
  --out results/runs/er3_table2_roundoff --jobs "$jobs" --plots "$@" || status=$?
mkdir -p results/clips
echo "=== clip: the five controllers of the controller study side by side"
build/armbench compare scenarios/arm3_all.json --size 1280x720 \
  --video results/clips/arm3_all.mp4 --quiet "$@" >/dev/null || status=$?
echo "wrote results/clips/arm3_all.mp4"
# The five-controller study's page shows the clip; results/report/index.html links every page.
build/armbench plot results/runs/arm3_all --clip results/clips/arm3_all.mp4 --quiet || status=$?
dirs=()
for s in scenarios/*.json; do dirs+=("results/runs/$(basename "$s" .json)"); done
dirs+=(results/runs/er3_table2_roundoff)
build/armbench plot "${dirs[@]}" --index results/report --quiet || status=$?
echo "wrote results/report/index.html"
exit $status
