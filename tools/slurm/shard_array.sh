#!/usr/bin/env bash
# One shard of an armbench sweep, variants or ensemble per Slurm array task.
#   sbatch --array=1-N tools/slurm/shard_array.sh SCENARIO ROOT [armbench run options...]
# Task K runs `armbench run SCENARIO --shard K/N --out ROOT/shard-K --resume`: N is the size of
# the array (SLURM_ARRAY_TASK_MAX, so the array must be 1-N), and --resume makes a preempted or
# requeued task continue where it stopped (finished members are kept as they finish). Run
# options (--set ..., --seeds ...) must be the same for every task: the merge refuses shards of
# different sweeps. Threads per task: --cpus-per-task (passed to --jobs). The binary is
# $ARMBENCH (default: armbench on PATH).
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
mkdir -p "$root"
exec "${ARMBENCH:-armbench}" run "$scenario" --shard "$k/$n" --out "$root/shard-$k" --resume \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet "$@"
