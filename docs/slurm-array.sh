#!/usr/bin/env bash
# Example SLURM array job for an abrods sweep: 20 tasks share the sweep's runs.
# Task i runs every 20th run of the sweep (runs are numbered in a fixed order,
# so the parts never overlap) and writes its own CSV; merge them afterwards:
#   scripts/abrods-sweep --merge sweep/shard-*.csv --out sweep.csv
#SBATCH --job-name=abrods-sweep
#SBATCH --array=0-19
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=logs/%A_%a.out
set -euo pipefail
mkdir -p sweep logs
scripts/abrods-sweep --grid trap.theta=20:140:10 --grid tau=2,5,20 --seeds 4 --jobs 1 --quiet \
  --shard "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}" \
  --workdir sweep/runs --out "sweep/shard-${SLURM_ARRAY_TASK_ID}.csv" -- --duration 300 --dt 0.02
