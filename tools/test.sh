#!/usr/bin/env bash
# The test job: build, then run the whole ctest suite (unit, model, regression, CLI, video).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cd build
ctest --output-on-failure -j"$(nproc 2>/dev/null || echo 2)" "$@"
