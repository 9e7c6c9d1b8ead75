#!/usr/bin/env bash
# Regenerates results/golden/*.json from the committed scenarios. Do this only on purpose:
# the commit message / issue note must say why, with the old and new numbers
# (git diff results/golden shows them).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
ARMBENCH_UPDATE_GOLDEN=1 build/tests/test_golden
git --no-pager diff --stat -- results/golden || true
