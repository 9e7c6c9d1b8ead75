#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Usage: tools/check_spdx.sh [--fix] [SOURCE_DIR]
# Every source file (C, C++, shell, Python, CMake, the pkg-config and CMake package templates,
# the LSan suppressions) under src/ include/ python/ examples/ tests/ bench/ tools/ fuzz/
# cmake/, and the top CMakeLists.txt and .ci/run, names its licence in a one-line comment at
# its top, `SPDX-License-Identifier: MIT` (line 1, or line 2 after a #! line). Lists every file
# without it and exits 1; with --fix inserts the line instead (after a merge brings in new
# files). ctest `spdx_headers` runs it.
set -euo pipefail
fix=0
if [ "${1:-}" = "--fix" ]; then
  fix=1
  shift
fi
cd "${1:-$(dirname "$0")/..}"
tag="SPDX-License-Identifier: MIT"
# One awk pass over every file: those without the line in their first two lines.
mapfile -d '' files < <({
  find src include python examples tests bench tools fuzz cmake -type f \( -name '*.cc' \
    -o -name '*.h' -o -name '*.hpp' -o -name '*.c' -o -name '*.sh' -o -name '*.py' \
    -o -name 'CMakeLists.txt' -o -name '*.cmake' -o -name '*.in' -o -name '*.supp' \) -print0
  printf '%s\0' CMakeLists.txt .ci/run
} | sort -z)
mapfile -t lacking < <(awk -v tag="$tag" 'FNR == 1 { if (NR > 1 && !ok) print prev; ok = 0; prev = FILENAME }
  FNR <= 2 && index($0, tag) { ok = 1 }
  END { if (NR > 0 && !ok) print prev }' "${files[@]}")
missing=0
for f in "${lacking[@]}"; do
  case "$f" in
  *.c | include/*.h) line="/* $tag */" ;;  # C headers and sources: C89-clean comments
  *.cc | *.h | *.hpp) line="// $tag" ;;
  *) line="# $tag" ;;
  esac
  if [ "$fix" = 1 ]; then
    if head -n 1 "$f" | grep -q '^#!'; then
      sed -i "1a $line" "$f"
    else
      sed -i "1i $line" "$f"
    fi
    echo "added: $f"
  else
    echo "no '$tag' in the first lines of $f"
    missing=$((missing + 1))
  fi
done
if [ "$missing" -gt 0 ]; then
  echo "$missing file(s) without a licence line; tools/check_spdx.sh --fix adds it"
  exit 1
fi
