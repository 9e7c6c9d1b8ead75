#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Submits an armbench sweep as an N-task job array plus the dependent merge, and prints the two
# job ids ("ARRAY_ID MERGE_ID"):
#   tools/slurm/submit.sh N SCENARIO ROOT RESULT [armbench run options...]
# Extra sbatch options (partition, time, cpus) go in $SBATCH_ARGS, e.g.
#   SBATCH_ARGS="--partition=short --cpus-per-task=4 --time=1:00:00" tools/slurm/submit.sh ...
# The merge runs when every array task has ended, however (afterany): it writes the result with
# failed members listed (exit 3), or refuses, naming the shard to rerun, when a task left its
# shard incomplete (exit 2; tools/slurm/merge.sh).
set -euo pipefail
if [ $# -lt 4 ]; then
  echo "usage: $0 N SCENARIO ROOT RESULT [armbench run options...]" >&2
  exit 2
fi
n=$1
scenario=$2
root=$3
result=$4
shift 4
here=$(cd "$(dirname "$0")" && pwd)
read -r -a extra <<<"${SBATCH_ARGS:-}"
mkdir -p "$root"
array=$(sbatch --parsable "${extra[@]}" --array=1-"$n" --output="$root/shard-%a.log" \
  "$here/shard_array.sh" "$scenario" "$root" "$@")
array=${array%%;*}
merge=$(sbatch --parsable "${extra[@]}" --dependency=afterany:"$array" --output="$root/merge.log" \
  "$here/merge.sh" "$root" "$n" "$result")
echo "$array ${merge%%;*}"
