#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian 12 packages armbench needs (only those missing), then configures and
# builds a Release tree in build/. Sourced-safe: every other tools/ script calls it first.
# Other trees (tools/test.sh --sanitize, tools/fuzz.sh) set ARMBENCH_BUILD_DIR,
# ARMBENCH_BUILD_TYPE, ARMBENCH_CMAKE_ARGS (extra cmake arguments, space-separated),
# ARMBENCH_EXTRA_PACKAGES and ARMBENCH_BUILD_TARGETS (space-separated; default all); unset, this
# script does what it always did. ARMBENCH_SETUP_TIMES=1 prints the build phase's time.
set -euo pipefail
cd "$(dirname "$0")/.."

# libqhull-dev: mujoco-config.cmake names /usr/include/libqhull_r, which only it provides.
# gnuplot-nox draws the figures (armbench plot / --plots).
# libssl-dev: libcrypto's SHA-256 of model files. libtinyxml2-dev: the MJCF DOM of model import.
# ninja-build: the build tool when present (link steps and up-to-date checks faster than make).
# libgtest-dev, libgmock-dev, libbenchmark-dev: configured in every tree (tests/, bench/).
# pybind11-dev, python3-dev, python3-numpy: the Python module (python/, docs/python.md).
packages=(build-essential cmake ninja-build pkg-config git
  libmujoco-dev libeigen3-dev libosmesa6-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libpng-dev libqhull-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libssl-dev libboost-dev libtinyxml2-dev
  gnuplot-nox
  pybind11-dev python3-dev python3-numpy)
# Only the tests use these, so a tree that builds only the program (tools/reproduce.sh:
# ARMBENCH_BUILD_TARGETS=armbench) does not install them:
# chromium opens report.html; python3-jsonschema: the metrics.json schema test;
# slurm-wlm, munge: the job-array test (tests/slurm/) starts a private one-node cluster;
# parallel: GNU parallel, the flow without Slurm of docs/many-machines.md (tests/gnu_parallel/);
# python3-pytest, jupyter-nbconvert, python3-ipykernel, python3-matplotlib: the Python module's
# tests and the notebook of examples/python/ that a test executes.
test_packages=(chromium python3-jsonschema slurm-wlm munge parallel
  python3-pytest jupyter-nbconvert python3-ipykernel python3-matplotlib)
read -r -a extra_packages <<<"${ARMBENCH_EXTRA_PACKAGES:-}"
packages+=("${extra_packages[@]}")
build_dir=${ARMBENCH_BUILD_DIR:-build}
read -r -a cmake_args <<<"${ARMBENCH_CMAKE_ARGS:-}"
read -r -a build_targets <<<"${ARMBENCH_BUILD_TARGETS:-all}"
if [ "${build_targets[*]}" = armbench ]; then test_packages=(); fi

# Those of `names` not installed, into the array named by `out`.
missing_of() {
  local -n out=$1
  shift
  out=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || out+=("$p")
  done
}
missing_of missing "${packages[@]}"
missing_of missing_tests "${test_packages[@]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
apt_install() {
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "$@"
}
if ((${#missing[@]} + ${#missing_tests[@]})); then
  $sudo apt-get update -qq
fi
if ((${#missing[@]})); then
  echo "setup: installing missing Debian packages: ${missing[*]}" >&2
  apt_install "${missing[@]}" >&2
  echo "setup: installed ${#missing[@]} packages in $SECONDS s" >&2
fi
# The packages only the tests use are needed only when ctest runs, so they install while the
# build runs (apt mostly waits on its downloads; docs/speed.md, "Build and set-up time"). Their
# output goes to a log, shown if they fail; the script never exits with apt still running.
tests_apt_pid=""
if ((${#missing_tests[@]})); then
  echo "setup: installing the tests' Debian packages while building: ${missing_tests[*]}" >&2
  tests_apt_log=$(mktemp)
  (
    started_at=$SECONDS
    apt_install "${missing_tests[@]}"
    echo "$((SECONDS - started_at))" >"$tests_apt_log.seconds"
  ) >"$tests_apt_log" 2>&1 &
  tests_apt_pid=$!
  trap 'if [ -n "$tests_apt_pid" ]; then wait "$tests_apt_pid" || true; fi' EXIT
fi
# Waits for the tests' packages; exits 1 with apt's output if they did not install.
wait_for_test_packages() {
  [ -n "$tests_apt_pid" ] || return 0
  if ! wait "$tests_apt_pid"; then
    tail -20 "$tests_apt_log" >&2
    echo "setup: installing ${missing_tests[*]} failed (apt's output above)" >&2
    exit 1
  fi
  echo "setup: installed ${#missing_tests[@]} test packages in $(cat "$tests_apt_log.seconds") s" \
    "beside the build" >&2
  rm -f "$tests_apt_log" "$tests_apt_log.seconds"
  tests_apt_pid=""
}

jobs=$(nproc 2>/dev/null || echo 2)
# ccache, when present, is used with paths relative to this checkout, so a second clone or
# worktree reuses the objects of the first (optional: the build works the same without it).
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="$PWD"
fi
# Ninja for a new tree when installed; a tree configured before keeps its generator (cmake
# refuses to switch one), so an existing build/ made with make goes on with make.
generator=()
if [ ! -f "$build_dir/CMakeCache.txt" ] && command -v ninja >/dev/null 2>&1; then
  generator=(-G Ninja)
fi
started=$SECONDS
cmake -S . -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE="${ARMBENCH_BUILD_TYPE:-Release}" \
  "${launcher[@]}" "${cmake_args[@]}" >/dev/null
log=$build_dir/build.log
if ! cmake --build "$build_dir" -j"$jobs" --target "${build_targets[@]}" >"$log" 2>&1; then
  grep -E -A3 'error|Error' "$log" | head -60 >&2
  echo "setup: build failed; full log in $log" >&2
  exit 1
fi
if [ "${ARMBENCH_SETUP_TIMES:-0}" = 1 ]; then  # tools/fresh_machine.sh: the phases' times
  echo "setup: configured and built ${build_targets[*]} in $((SECONDS - started)) s" >&2
fi
wait_for_test_packages
