#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every gtest case in tests/ has a short name and its claim in a comment: the name (the part
# after the suite in TEST/TEST_F/TEST_P) is at most 32 characters, and the line right above the
# TEST is a `//` comment saying what the test shows (the claim a failure would contradict). A
# long name carried the claim before; a name is for `--gtest_filter` and ctest -R, a comment is
# for the reader. Lists every case that breaks either rule and exits 1 (ctest test_names).
# Usage: tools/check_test_names.sh [DIR...]   (default tests/)
set -euo pipefail
cd "$(dirname "$0")/.."
max_name=32
(($#)) || set -- tests
mapfile -d '' files < <(find "$@" -type f \( -name '*.cc' -o -name '*.h' \) -print0 | sort -z)
((${#files[@]})) || exit 0
awk -v max="$max_name" '
  FNR == 1 { prev = "" }
  /^(TEST|TEST_F|TEST_P)\(/ {
    s = $0; sub(/^[A-Z_]+\([ \t]*/, "", s); split(s, part, /[ \t]*,[ \t]*/)
    suite = part[1]; name = part[2]; sub(/[ \t]*\).*/, "", name)
    if (length(name) > max) {
      printf "%s:%d: %s.%s: name of %d characters (at most %d; the claim goes in a comment)\n",
             FILENAME, FNR, suite, name, length(name), max
      bad++
    }
    if (prev !~ /^[ \t]*\/\//) {
      printf "%s:%d: %s.%s: no // comment on the line above saying what it shows\n",
             FILENAME, FNR, suite, name
      bad++
    }
  }
  { prev = $0 }
  END { if (bad) { printf "%d finding(s)\n", bad; exit 1 } }' "${files[@]}"
