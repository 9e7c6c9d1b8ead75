#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Usage: tools/check_spdx.sh [--fix] [SOURCE_DIR]
# Every source file under src/ tests/ bench/ tools/ fuzz/ (C++, shell, Python, CMake, the LSan
# suppressions) names its licence in a one-line comment at its top, `SPDX-License-Identifier:
# MIT` (line 1, or line 2 after a #! line). Lists every file without it and exits 1; with --fix
# inserts the line instead (after a merge brings in new files). ctest `spdx_headers` runs it.
set -euo pipefail
fix=0
if [ "${1:-}" = "--fix" ]; then
  fix=1
  shift
fi
cd "${1:-$(dirname "$0")/..}"
tag="SPDX-License-Identifier: MIT"
missing=0
while IFS= read -r -d '' f; do
  if head -n 2 "$f" | grep -q "$tag"; then continue; fi
  case "$f" in
  *.cc | *.h) line="// $tag" ;;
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
done < <(find src tests bench tools fuzz -type f \( -name '*.cc' -o -name '*.h' -o -name '*.sh' \
  -o -name '*.py' -o -name 'CMakeLists.txt' -o -name '*.cmake' -o -name '*.supp' \) -print0 | sort -z)
if [ "$missing" -gt 0 ]; then
  echo "$missing file(s) without a licence line; tools/check_spdx.sh --fix adds it"
  exit 1
fi
