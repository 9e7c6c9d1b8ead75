#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Usage: test_gnu_parallel.sh ARMBENCH_EXE SOURCE_DIR
# The "Without Slurm" flow of docs/many-machines.md, as written there: its two command lines (GNU parallel
# running the shards with --resume, then armbench merge) are taken from that page and run on a
# small copy of the noise sweep (2 x 2 cells x 2 seeds, 0.6 s); the merged result must equal a
# local `--jobs 2` run byte for byte (tests/same_result.py), and rerunning the parallel line
# (--resume) must recompute nothing, leaving every member's file as it was. Exit 77 (ctest: skipped)
# when GNU parallel (Debian package `parallel`, tools/setup.sh) is not installed.
set -euo pipefail
exe=$(readlink -f "$1")
src=$(readlink -f "$2")
if ! command -v parallel >/dev/null || ! parallel --version 2>/dev/null | grep -q "GNU parallel"; then
  echo "SKIP: GNU parallel is not installed (Debian package 'parallel', tools/setup.sh)"
  exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() {
  echo "FAIL: $*"
  exit 1
}

# The page's block: the line starting "parallel armbench run" (with its continuation) and the
# "armbench merge" line after it.
block=$(awk '/^\*\*Without Slurm\*\*/{on=1} on&&/^```$/{n++; if(n==2) exit; next} on&&n==1' \
  "$src/docs/many-machines.md")
run_line=$(printf '%s\n' "$block" | sed -n '/^parallel armbench run/,/[^\\]$/p' | sed 's/\\$//' | tr '\n' ' ')
merge_line=$(printf '%s\n' "$block" | grep '^armbench merge ')
[ -n "$run_line" ] || fail "docs/many-machines.md has no 'parallel armbench run' line under **Without Slurm**"
[ -n "$merge_line" ] || fail "docs/many-machines.md has no 'armbench merge' line under **Without Slurm**"
echo "docs: $run_line"
echo "docs: $merge_line"

# A small copy of the page's sweep (same fields, absolute model path).
python3 - "$src/scenarios/er3_noise_study.json" "$tmp/small.json" <<'PY'
import json, os, sys
def merged(target, patch):  # the override rule: objects merge key by key, null removes
    if not isinstance(patch, dict) or not isinstance(target, dict): return patch
    out = dict(target)
    for k, v in patch.items():
        if v is None: out.pop(k, None)
        else: out[k] = merged(out.get(k), v)
    return out
s = json.load(open(sys.argv[1]))
if "base" in s:  # a derived scenario: its base (same directory) with its differences
    base = json.load(open(os.path.join(os.path.dirname(sys.argv[1]), s.pop("base"))))
    s = merged(base, s)
s["model"] = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(sys.argv[1])), s["model"]))
s["duration"] = 0.6
s["ensemble"]["seeds"] = 2
s["sweep"]["axes"] = [
    {"name": "noise_std", "paths": ["sensors.position.noise_std"], "values": [0, 0.001]},
    {"name": "mismatch", "paths": ["observers.*.nominal.mass_scale"], "values": [1, 1.2]},
]
json.dump(s, open(sys.argv[2], "w"), indent=2)
PY

cd "$tmp"
# The page's lines with this build's binary and the small scenario in place of the study.
readme_cmd() {
  printf '%s' "$1" | sed -e "s#armbench #$exe #g" \
    -e "s#scenarios/er3_noise_study.json#$tmp/small.json#g"
}
eval "$(readme_cmd "$run_line")" || fail "the page's parallel line failed"
ls -d shards/* >/dev/null || fail "no shards written"
# Members' files (shards/K/members/): what a rerun must not recompute (shard.json, the
# shard's manifest, is rewritten by every run).
stamp=$(find shards -path '*/members/*' -type f -printf '%p %T@\n' | sort)
[ -n "$stamp" ] || fail "no member files under shards/*/members/"
eval "$(readme_cmd "$run_line")" || fail "rerunning the page's parallel line (--resume) failed"
[ "$(find shards -path '*/members/*' -type f -printf '%p %T@\n' | sort)" = "$stamp" ] ||
  fail "--resume rewrote the files of complete members"
eval "$(readme_cmd "$merge_line")" || fail "the page's merge line failed"
merged=$(printf '%s' "$merge_line" | awk '{print $3}')
[ -d "$merged" ] || fail "the merge wrote no $merged"
"$exe" run small.json --jobs 2 --quiet --out local >/dev/null
python3 "$src/tests/same_result.py" local "$merged"
echo "PASS"
