#!/usr/bin/env bash
# The main job: build, then run every scenario in scenarios/ (both studies), printing each
# study's table and claims ledger. Results land in results/runs/<scenario>/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
status=0
for s in scenarios/*.json; do
  echo "=== $s"
  build/armbench run "$s" "$@" || status=$?
done
exit $status
