#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Regenerates results/golden/*.json from the runs listed in results/golden/MANIFEST. Do this only
# on purpose: the commit message must say why, with the old and new numbers. Each golden file
# is written by `armbench check RESULT_DIR --write`, the same code that `armbench check
# --against` (and tests/studies/test_golden.cc) compares with.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
exe=${ARMBENCH:-build/armbench}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
grep -v '^#' results/golden/MANIFEST | while read -r golden scenario args; do
  [ -n "$golden" ] || continue
  # shellcheck disable=SC2086
  "$exe" run "$scenario" $args --out "$tmp/${golden%.json}" --quiet --jobs 2 >/dev/null
  "$exe" check "$tmp/${golden%.json}" --write "results/golden/$golden" \
    --about "armbench run $scenario $args"
done
git --no-pager diff --stat -- results/golden || true
