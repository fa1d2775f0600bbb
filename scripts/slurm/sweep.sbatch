#!/usr/bin/env bash
# One shard of a sweep, or of a study (mocaman experiment), per task of a Slurm job array; 0- and
# 1-based arrays alike (--shard slurm reads SLURM_ARRAY_TASK_ID, _MIN and _COUNT). -j follows
# --cpus-per-task: a run is one thread.
#   sbatch --array=0-3 --cpus-per-task=2 scripts/slurm/sweep.sbatch [sweep|experiment] FILE.yaml OUT [MOCAMAN]
# writes OUT/shards/<task id>/; scripts/slurm/merge.sbatch joins them (submit.sh does both).
#SBATCH --job-name=mocaman-shard
set -euo pipefail
usage="usage: sweep.sbatch [sweep|experiment] FILE.yaml OUT [MOCAMAN]"
command=sweep
case "${1:-}" in sweep | experiment) command=$1; shift ;; esac
file=${1:?$usage}
out=${2:?$usage}
mocaman=${3:-mocaman}
: "${SLURM_ARRAY_TASK_ID:?not a Slurm array task (sbatch --array=...)}"
exec "$mocaman" "$command" "$file" --shard slurm -j "${SLURM_CPUS_PER_TASK:-1}" --resume \
  -o "$out/shards/$SLURM_ARRAY_TASK_ID"
