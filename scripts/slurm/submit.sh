#!/usr/bin/env bash
# Submits a sweep, or a study (experiment), as a Slurm job array of TASKS shards and the merge that
# depends on it; prints the two job ids. Extra sbatch options (partition, time, ...) go in SBATCH_*
# variables as usual.
#   scripts/slurm/submit.sh [sweep|experiment] FILE.yaml OUT TASKS [CPUS_PER_TASK] [MOCAMAN]
set -euo pipefail
usage="usage: submit.sh [sweep|experiment] FILE.yaml OUT TASKS [CPUS_PER_TASK] [MOCAMAN]"
here=$(cd "$(dirname "$0")" && pwd)
command=sweep
case "${1:-}" in sweep | experiment) command=$1; shift ;; esac
file=$(realpath "${1:?$usage}")
out=$(realpath -m "${2:?$usage}")
tasks=${3:?$usage}
cpus=${4:-1}
mocaman=${5:-mocaman}
mkdir -p "$out/logs"
array=$(sbatch --parsable --array=1-"$tasks" --cpus-per-task="$cpus" --output="$out/logs/shard_%A_%a.out" \
  "$here/sweep.sbatch" "$command" "$file" "$out" "$mocaman")
array=${array%%;*}
merge=$(sbatch --parsable --dependency=afterok:"$array" --output="$out/logs/merge_%j.out" \
  "$here/merge.sbatch" "$command" "$file" "$out" "$mocaman")
echo "$array ${merge%%;*}"
