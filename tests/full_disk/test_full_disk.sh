#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every command that writes, on a full file system: exit 3 and one line naming the file it could
# not write, and nothing left behind that looks complete (no result, no temporary). The full
# file system is a small tmpfs filled to the last byte, so it needs root (mount); skipped with
# exit 77 otherwise. Usage: test_full_disk.sh ARMBENCH SOURCE_DIR
set -uo pipefail
exe=$1
src=$2
if [ "$(id -u)" != 0 ]; then
  echo "skipped: mounting a small tmpfs needs root"
  exit 77
fi
work=$(mktemp -d)
full=$work/full
mkdir -p "$full"
if ! mount -t tmpfs -o size=4m tmpfs "$full" 2>/dev/null; then
  echo "skipped: cannot mount a tmpfs here"
  rm -rf "$work"
  exit 77
fi
trap 'umount "$full" 2>/dev/null; rm -rf "$work"' EXIT
failures=0
sim1=$src/scenarios/arm3_sim1.json
er3=$src/scenarios/er3_table2.json
short="--set duration=0.6 --quiet"

# Inputs made on the roomy disk: a result, shards of a variants scenario.
"$exe" run "$sim1" $short --out "$work/sim1" >/dev/null || { echo "setup run failed"; exit 1; }
echo "<html></html>" >"$work/sim1/report.html"  # a page for the index to list
"$exe" run "$src/scenarios/arm3_all.json" $short --shard 1/1 --out "$work/shard1" >/dev/null ||
  { echo "setup shard failed"; exit 1; }
# An observer run, its exported inputs and an estimate (the true torque) for score.
"$exe" run "$er3" $short --out "$work/er3" >/dev/null || { echo "setup er3 run failed"; exit 1; }
"$exe" export "$work/er3" -o "$work/inputs.csv" --quiet || { echo "setup export failed"; exit 1; }
awk -F, 'NR == 1 { printf "t"; for (j = 1; j <= 6; ++j) printf ",tau_hat%d", j; print ""; next }
  { printf "%s", $1; for (j = 8; j <= 13; ++j) printf ",%s", $j; print "" }' "$work/inputs.csv" \
  >"$work/estimates.csv"

# Fills the file system: after this, writing one byte fails with ENOSPC.
fill() {
  rm -rf "${full:?}"/*
  cp -r "$work/sim1" "$full/result"  # a result to plot in place
  dd if=/dev/zero of="$full/filler" bs=4k 2>/dev/null
  dd if=/dev/zero of="$full/filler2" bs=1 2>/dev/null
}

# The files on the full file system beside the result copied there (which plot may change),
# and any temporary (empty directories do not look like a result).
listing() { (cd "$full" && find . -path ./result -prune -o \( -type f -o -name '*.tmp-*' \) -print | sort); }
# Everything, the result copied there included (for a command that must leave it as it was).
listing_all() { (cd "$full" && find . | sort); }

# expect NAME FILE_NAMED COMMAND...: exit 3, one line on stderr naming FILE_NAMED with the
# reason, and nothing new on the full file system.
expect() {
  local name=$1 named=$2
  shift 2
  fill
  local before after code ok=1 list=${LISTING:-listing}
  before=$($list)
  "$@" >/dev/null 2>"$work/err"
  code=$?
  after=$($list)
  [ "$code" = 3 ] || ok=0
  [ "$(grep -c . "$work/err")" = 1 ] || ok=0
  grep -qF -- "$named" "$work/err" || ok=0
  grep -q "No space left on device\|standard output: cannot write" "$work/err" || ok=0
  [ "$before" = "$after" ] || ok=0
  if [ $ok = 1 ]; then
    echo "ok   $name: $(cat "$work/err")"
  else
    echo "FAIL $name: exit $code, stderr:"
    sed 's/^/     /' "$work/err"
    echo "     left behind: $(diff <(echo "$before") <(echo "$after") | grep '^>' | tr '\n' ' ')"
    failures=$((failures + 1))
  fi
}

expect run "$full/run/" "$exe" run "$sim1" $short --out "$full/run"
expect run_frame "$full/still.png" "$exe" run "$sim1" $short --out "$work/r2" --force \
  --frame 0.5 "$full/still.png"
expect run_video "$full/clip.mp4" "$exe" run "$sim1" $short --out "$work/r3" --force \
  --video "$full/clip.mp4" --size 320x240 --to 0.3
expect compare_frame "$full/cmp.png" "$exe" compare "$sim1" $short --out "$work/cmp" --force \
  --frame 0.5 "$full/cmp.png"
expect run_shard "$full/shard/" "$exe" run "$src/scenarios/arm3_all.json" $short --shard 1/1 \
  --out "$full/shard"
expect merge "$full/merged/" "$exe" merge "$full/merged" "$work/shard1" --quiet
expect calibrate "$full/cal/" "$exe" calibrate "$er3" --set duration=0.6 --seeds 1 \
  --table-seeds 0 --bracket 1e-4,1e-2 --quiet --out "$full/cal"
expect robustness "$full/rob/" "$exe" robustness "$er3" --set duration=0.6 --seeds 2 --quiet \
  --out "$full/rob"
expect check_write "$full/golden.json" "$exe" check "$work/sim1" --write "$full/golden.json"
# The figures are committed as a directory: a failed drawing leaves the result as it was.
LISTING=listing_all expect plot "$full/result/figures" "$exe" plot "$full/result" --quiet
expect plot_index "$full/index/index.html" "$exe" plot --index "$full/index" "$work/sim1"
expect model_import "$full/er3_torque.xml" "$exe" model import "$src/models/er3.xml" \
  -o "$full/er3_torque.xml"
expect init "$full/init.json" "$exe" init --model "$src/models/er3.xml" --study observer \
  -o "$full/init.json"
expect export "$full/inputs.csv" "$exe" export "$work/er3" -o "$full/inputs.csv" --quiet
expect score "$full/scored/" "$exe" score "$work/er3" --estimates "$work/estimates.csv" \
  --out "$full/scored" --quiet
expect compare_video "$full/cmp.mp4" "$exe" compare "$sim1" "$sim1" $short --out "$work/cmp2" \
  --force --video "$full/cmp.mp4" --size 320x240 --to 0.3
# The report on stdout is an output too.
expect stdout_list "standard output" sh -c "'$exe' list > /dev/full"
expect stdout_run "standard output" sh -c "'$exe' run '$sim1' --set duration=0.6 --out '$work/r4' --force --quiet > /dev/full"
expect stdout_validate "standard output" sh -c "'$exe' validate '$sim1' > /dev/full"

if [ $failures -gt 0 ]; then
  echo "$failures command(s) did not report the full disk as exit 3 naming the file"
  exit 1
fi
echo "every writing command: exit 3 naming the file"
