#!/usr/bin/env bash
# Submits a sweep as a Slurm job array of TASKS shards and the merge that depends on it; prints
# the two job ids. Extra sbatch options (partition, time, ...) go in SBATCH_* variables as usual.
#   scripts/slurm/submit.sh SWEEP.yaml OUT TASKS [CPUS_PER_TASK] [MOCAMAN]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
sweep=$(realpath "${1:?usage: submit.sh SWEEP.yaml OUT TASKS [CPUS_PER_TASK] [MOCAMAN]}")
out=$(realpath -m "${2:?usage: submit.sh SWEEP.yaml OUT TASKS [CPUS_PER_TASK] [MOCAMAN]}")
tasks=${3:?usage: submit.sh SWEEP.yaml OUT TASKS [CPUS_PER_TASK] [MOCAMAN]}
cpus=${4:-1}
mocaman=${5:-mocaman}
mkdir -p "$out/logs"
array=$(sbatch --parsable --array=1-"$tasks" --cpus-per-task="$cpus" --output="$out/logs/sweep_%A_%a.out" \
  "$here/sweep.sbatch" "$sweep" "$out" "$mocaman")
array=${array%%;*}
merge=$(sbatch --parsable --dependency=afterok:"$array" --output="$out/logs/merge_%j.out" \
  "$here/merge.sbatch" "$sweep" "$out" "$mocaman")
echo "$array ${merge%%;*}"
