#!/usr/bin/env bash
# Joins the shards of scripts/slurm/sweep.sbatch: a sweep's into OUT/results.csv, a study's into
# the study directory OUT/study (runs.csv, the run directories, summary.csv, pairs.csv, report.md).
# Submitted with --dependency=afterok:<array job id>, so it runs only when every task succeeded.
#   sbatch --dependency=afterok:JOBID scripts/slurm/merge.sbatch [sweep|experiment] FILE.yaml OUT [MOCAMAN]
#SBATCH --job-name=mocaman-merge
set -euo pipefail
usage="usage: merge.sbatch [sweep|experiment] FILE.yaml OUT [MOCAMAN]"
command=sweep
case "${1:-}" in sweep | experiment) command=$1; shift ;; esac
file=${1:?$usage}
out=${2:?$usage}
mocaman=${3:-mocaman}
if [ "$command" = experiment ]; then
  exec "$mocaman" experiment "$file" --merge "$out"/shards/* -o "$out/study"
fi
exec "$mocaman" sweep "$file" --merge "$out"/shards/* -o "$out"
