#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The test job: build, then run the whole ctest suite (unit, model, regression, CLI, video).
#   tools/test.sh [CTEST ARGS]              Release tree build/ (the README's test command; CI)
#   tools/test.sh --sanitize [CTEST ARGS]   AddressSanitizer + UndefinedBehaviorSanitizer tree
#                                           build-asan/ (RelWithDebInfo), same suite
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--sanitize" ]; then
  shift
  source tools/sanitizer_env.sh
  # clang for C and C++, like the fuzz tree (tools/fuzz.sh): one sanitizer runtime (a C plugin built
  # by gcc with -fsanitize=address cannot load into a clang ASan process), and it builds this tree in
  # about half the time gcc-12 needs with -fsanitize=undefined. Not a unity build: each file
  # compiled alone shows an include it lacks (a unity batch lends it the includes of the others).
  ARMBENCH_BUILD_DIR=build-asan ARMBENCH_BUILD_TYPE=RelWithDebInfo \
    ARMBENCH_EXTRA_PACKAGES="clang libclang-rt-14-dev" \
    ARMBENCH_CMAKE_ARGS="-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DARMBENCH_SANITIZE=address,undefined -DCMAKE_UNITY_BUILD=OFF" \
    bash tools/setup.sh
  cd build-asan
else
  bash tools/setup.sh
  cd build
fi
ctest --output-on-failure -j"$(nproc 2>/dev/null || echo 2)" "$@"
