#!/usr/bin/env bash
# The main job: set up and build, then run every scenario in scenarios/ (both studies), printing
# each study's table and claims ledger. Results land in results/runs/<scenario>/ (the clip's
# runs in results/compare/arm3_all/) and the five-controller clip in results/clips/arm3_all.mp4.
# Extra arguments go to every run.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
jobs=$(nproc 2>/dev/null || echo 2)
status=0
for s in scenarios/*.json; do
  echo "=== $s"
  build/armbench run "$s" --jobs "$jobs" "$@" || status=$?
done
mkdir -p results/clips
echo "=== clip: the five controllers of the controller study side by side"
build/armbench compare scenarios/arm3_all.json --size 1280x720 \
  --video results/clips/arm3_all.mp4 --quiet "$@" >/dev/null || status=$?
echo "wrote results/clips/arm3_all.mp4"
exit $status
