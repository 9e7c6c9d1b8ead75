#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The merge after a shard array (tools/slurm/shard_array.sh), as a dependent job that runs
# however the array's tasks ended (afterany):
#   sbatch --dependency=afterany:ARRAY_JOB_ID tools/slurm/merge.sh ROOT N RESULT
# writes RESULT from ROOT/shard-1 .. ROOT/shard-N with armbench merge, which is the check of
# completeness: a shard that crashed, was cancelled or timed out leaves members missing, and the
# merge refuses (exit 2, nothing written, one line naming the first missing member and the
# shard to rerun with --resume). A member that failed is a result: the merge writes RESULT with
# it listed (FAILED.txt of its run, the summary), prints one "FAILED member ..." line per
# failed member and exits 3. The binary is $ARMBENCH (default: armbench).
#SBATCH --job-name=armbench-merge
set -euo pipefail
if [ $# -ne 3 ]; then
  echo "usage: sbatch --dependency=afterany:JOBID $0 ROOT N RESULT" >&2
  exit 2
fi
dirs=()
for k in $(seq "$2"); do dirs+=("$1/shard-$k"); done
exec "${ARMBENCH:-armbench}" merge "$3" "${dirs[@]}"
