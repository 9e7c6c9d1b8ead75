#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# One shard of an armbench sweep, variants or ensemble per Slurm array task.
#   sbatch --array=1-N tools/slurm/shard_array.sh SCENARIO ROOT [armbench run options...]
# Task K runs `armbench run SCENARIO --shard K/N --out ROOT/shard-K --resume`: N is the size of
# the array (SLURM_ARRAY_TASK_MAX, so the array must be 1-N), and --resume makes a preempted or
# requeued task continue where it stopped (finished members are kept as they finish). Run
# options (--set ..., --seeds ...) must be the same for every task: the merge refuses shards of
# different sweeps. Threads per task: --cpus-per-task (passed to --jobs). The binary is
# $ARMBENCH (default: armbench on PATH).
# Exit status (what sacct shows for the task):
#   0  the shard is complete, every member succeeded;
#   3  the shard is complete and some members failed (diverged): each failure is recorded in
#      the shard and listed by the merge; the shard's work is done, a rerun changes nothing;
#   anything else: the shard is incomplete (crashed, killed, cancelled, bad input, a member file
#      that could not be written: armbench's own exit code, or 1 when armbench ended with 0 or 3
#      but a member file of this shard is missing). Rerun the task; --resume keeps what is done.
#SBATCH --job-name=armbench-shard
#SBATCH --requeue
set -euo pipefail
if [ $# -lt 2 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=1-N $0 SCENARIO ROOT [armbench run options...]" >&2
  exit 2
fi
scenario=$1
root=$2
shift 2
if [ "${SLURM_ARRAY_TASK_MIN:-1}" != 1 ]; then
  echo "$0: the array must be 1-N (got ${SLURM_ARRAY_TASK_MIN}-${SLURM_ARRAY_TASK_MAX})" >&2
  exit 2
fi
n=$SLURM_ARRAY_TASK_MAX
k=$SLURM_ARRAY_TASK_ID
out=$root/shard-$k
mkdir -p "$root"
status=0
"${ARMBENCH:-armbench}" run "$scenario" --shard "$k/$n" --out "$out" --resume \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet "$@" || status=$?
if [ "$status" -ne 0 ] && [ "$status" -ne 3 ]; then
  echo "$0: shard $k/$n incomplete (armbench exit $status); rerun it, --resume keeps what is done" >&2
  exit "$status"
fi
# Complete means a member file for every member i of the sweep with i mod N = K - 1
# (runner/shard.h); shard.json records the sweep's member count.
members=$(sed -n 's/^  "members": \([0-9][0-9]*\),*$/\1/p' "$out/shard.json")
if [ -z "$members" ]; then
  echo "$0: shard $k/$n: $out/shard.json names no member count" >&2
  exit 1
fi
for ((i = k - 1; i < members; i += n)); do
  if [ ! -f "$(printf '%s/members/m%06d.json' "$out" "$i")" ]; then
    echo "$0: shard $k/$n incomplete: member $i has no file in $out/members; rerun it" >&2
    exit 1
  fi
done
if [ "$status" -eq 3 ]; then
  echo "$0: shard $k/$n complete; some members failed, recorded and listed by the merge" >&2
fi
exit "$status"
