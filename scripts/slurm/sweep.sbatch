#!/usr/bin/env bash
# One shard of a sweep per task of a Slurm job array; 0- and 1-based arrays alike (--shard slurm
# reads SLURM_ARRAY_TASK_ID, _MIN and _COUNT). -j follows --cpus-per-task: a run is one thread.
#   sbatch --array=0-3 --cpus-per-task=2 scripts/slurm/sweep.sbatch SWEEP.yaml OUT [MOCAMAN]
# writes OUT/shards/<task id>/results.csv; scripts/slurm/merge.sbatch joins them (submit.sh does both).
#SBATCH --job-name=mocaman-sweep
set -euo pipefail
sweep=${1:?usage: sweep.sbatch SWEEP.yaml OUT [MOCAMAN]}
out=${2:?usage: sweep.sbatch SWEEP.yaml OUT [MOCAMAN]}
mocaman=${3:-mocaman}
: "${SLURM_ARRAY_TASK_ID:?not a Slurm array task (sbatch --array=...)}"
exec "$mocaman" sweep "$sweep" --shard slurm -j "${SLURM_CPUS_PER_TASK:-1}" --resume \
  -o "$out/shards/$SLURM_ARRAY_TASK_ID"
