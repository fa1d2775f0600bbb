#!/usr/bin/env bash
# Joins the shards of scripts/slurm/sweep.sbatch into OUT/results.csv; submitted with
# --dependency=afterok:<array job id>, so it runs only when every task succeeded.
#   sbatch --dependency=afterok:JOBID scripts/slurm/merge.sbatch SWEEP.yaml OUT [MOCAMAN]
#SBATCH --job-name=mocaman-merge
set -euo pipefail
sweep=${1:?usage: merge.sbatch SWEEP.yaml OUT [MOCAMAN]}
out=${2:?usage: merge.sbatch SWEEP.yaml OUT [MOCAMAN]}
mocaman=${3:-mocaman}
exec "$mocaman" sweep "$sweep" --merge "$out"/shards/* -o "$out"
