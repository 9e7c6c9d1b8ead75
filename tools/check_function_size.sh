#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Two code checks that take a second (ctest code_checks; run by tools/test.sh like every test):
# 1. No function longer than 80 lines of body, counted on clang-format's layout (.clang-format):
#    a function's body opens with '{' at the end of its signature line and closes with '}' at
#    column 0; a member function defined in the body of a type opened at column 0 opens at the
#    end of a one-line signature two spaces in and closes with '}' two spaces in. Lambdas count
#    as part of the function that holds them. clang-tidy's readability-function-size
#    would need a full parse of every file (minutes on two cores) for the same answer here.
# 2. No tracker ids ("issue 12", "#12") in source, tests or tools: a comment says why, not which
#    ticket asked.
# Functions still longer than 80 lines are listed below with their length: such an entry may
# only shrink (the check fails if it grows, and when it is split the entry must be removed).
# Usage: tools/check_function_size.sh [--list]   (--list: every function with its length)
set -euo pipefail
cd "$(dirname "$0")/.."
max_lines=80

# FILE FUNCTION BODY_LINES: functions allowed over the limit until they are split (none now;
# an entry here is a debt with its size, and may only shrink).
pending=""

measure() {
  awk '
    function reset() { sig = "" }
    FNR == 1 { reset(); in_func = 0; in_type = 0 }
    in_func { if ($0 ~ /^}/) { print FILENAME, name, FNR - start - 1; in_func = 0; reset() } next }
    in_type {  # a type at column 0: its member functions defined in the body, one level in
      if ($0 ~ /^}/) { in_type = 0; in_member = 0; reset(); next }
      if (in_member) { if ($0 ~ /^  }/) { print FILENAME, name, FNR - start - 1; in_member = 0 } next }
      if ($0 ~ /^  [A-Za-z_~].*\)[ \t]*(const)?[ \t]*(noexcept)?[ \t]*(override|final)?[ \t]*\{[ \t]*$/ &&
          $0 !~ /^  (struct|class|union|enum|namespace|if|for|while|switch|return)[ \t(]/) {
        s = $0; sub(/\(.*/, "", s); n = split(s, w, /[ \t*&]+/); name = w[n] == "" ? "?" : w[n]
        start = FNR; in_member = 1
      }
      next
    }
    /^[ \t]*$/ || /^[ \t]*(\/\/|#)/ { reset(); next }
    {
      sig = sig " " $0
      if ($0 ~ /;[ \t]*$/ || $0 ~ /^}/) { reset(); next }
      if ($0 !~ /\{[ \t]*$/) next
      if (sig ~ /^[ \t]*(namespace|extern)[ \t]/) { reset(); next }
      if (sig ~ /\)[ \t]*(const)?[ \t]*(noexcept)?[ \t]*(override|final)?[ \t]*(->[^={]*)?\{[ \t]*$/ &&
          sig !~ /^[ \t]*(struct|class|union|enum)[ \t]/) {
        s = sig; sub(/\(.*/, "", s); n = split(s, w, /[ \t*&]+/); name = w[n] == "" ? "?" : w[n]
        start = FNR; in_func = 1; next
      }
      if ($0 ~ /^[^ \t]/) in_type = 1  # a type or a table opened at column 0
      reset()
    }' "$@"
}

mapfile -t files < <(find src python bench fuzz examples tests -name '*.cc' -o -name '*.h' -o -name '*.c' | sort)
if [ "${1:-}" = "--list" ]; then
  measure "${files[@]}" | sort -k3,3nr
  exit 0
fi

failures=0
while read -r file name lines; do
  [ "$lines" -gt "$max_lines" ] || continue
  allowed=$(awk -v f="$file" -v n="$name" '$1 == f && $2 == n { print $3 }' <<<"$pending")
  if [ -z "$allowed" ]; then
    echo "$file: $name: $lines lines, expected at most $max_lines (split it into named steps)"
    failures=$((failures + 1))
  elif [ "$lines" -gt "$allowed" ]; then
    echo "$file: $name: $lines lines, grew beyond the $allowed it is listed with (split it)"
    failures=$((failures + 1))
  fi
done < <(measure "${files[@]}")
while read -r file name allowed; do
  [ -n "$file" ] || continue
  now=$(measure "$file" 2>/dev/null | awk -v n="$name" '$2 == n { print $3 }' | sort -nr | head -1)
  if [ -z "$now" ] || [ "$now" -le "$max_lines" ]; then
    echo "tools/check_function_size.sh: $file $name is no longer over $max_lines lines; remove it from the pending list"
    failures=$((failures + 1))
  fi
done <<<"$pending"

# Tracker ids: "issue 8", "bug 3", "#12" (a CSS colour such as #444 has three or six digits).
if grep -rnE '\b([Ii]ssue|[Tt]icket|[Bb]ug)s? #?[0-9]+\b|(^|[[:space:](\[])#[0-9]{1,2}\b' \
  --include='*.cc' --include='*.h' --include='*.c' --include='*.py' --include='*.sh' \
  --include='*.txt' --include='*.cmake' --exclude=check_function_size.sh src tests python bench fuzz examples include tools cmake; then
  echo "tracker ids above: say why in the comment instead"
  failures=$((failures + 1))
fi

if [ $failures -gt 0 ]; then
  echo "$failures code check(s) failed"
  exit 1
fi
echo "every function at most $max_lines lines${pending:+ ($(grep -c . <<<"$pending") pending)}, no tracker ids"
