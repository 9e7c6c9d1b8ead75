#!/usr/bin/env bash
# The merge after a shard array (tools/slurm/shard_array.sh), as a dependent job:
#   sbatch --dependency=afterok:ARRAY_JOB_ID tools/slurm/merge.sh ROOT N RESULT
# writes RESULT from ROOT/shard-1 .. ROOT/shard-N (armbench merge: exit 2 and nothing written
# when a shard is missing or of another sweep). The binary is $ARMBENCH (default: armbench).
#SBATCH --job-name=armbench-merge
set -euo pipefail
if [ $# -ne 3 ]; then
  echo "usage: sbatch --dependency=afterok:JOBID $0 ROOT N RESULT" >&2
  exit 2
fi
root=$1
n=$2
result=$3
dirs=()
for k in $(seq "$n"); do dirs+=("$root/shard-$k"); done
exec "${ARMBENCH:-armbench}" merge "$result" "${dirs[@]}"
