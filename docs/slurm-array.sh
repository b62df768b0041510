#!/usr/bin/env bash
# Example SLURM array job for an abrods sweep: 20 tasks share the sweep's runs.
# ASSUMES the sweep tool `abrods-sweep` with `--shard i/n` (not written yet;
# see the science issue): task i runs every n-th run of the sweep and writes
# its own CSV rows, which are concatenated afterwards.
#SBATCH --job-name=abrods-sweep
#SBATCH --array=0-19
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=logs/%A_%a.out
set -euo pipefail
mkdir -p sweep
abrods-sweep --config models/periodic-19.3l.ini --shard "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}" \
  --out "sweep/shard-${SLURM_ARRAY_TASK_ID}.csv" --quiet
# Afterwards: head -1 sweep/shard-0.csv > sweep.csv; tail -q -n +2 sweep/shard-*.csv >> sweep.csv
