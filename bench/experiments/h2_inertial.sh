#!/usr/bin/env bash
# (h2) Overdamped against inertial dynamics near the transition (issue 12,
# step 1): the grid of (h) (theta 100..140 deg, tau 20 s, 900 s, the paper's
# periodic box, 8 seeds) with dynamics = inertial (momentum-time 0.05 s, the
# default; the paper's rods are Newtonian, and restitution only acts with
# inertia), at the default accuracy. Compared with conv_default.d by
# summarize_convergence.py. Resumable; shard k holds seed k+1 of every angle.
# BINARY=path runs a copy of abrods; every run of a workdir must come from one
# build (compare only with a conv_default.d made by the same build).
source "$(dirname "$0")/common.sh"
sharded_sweep conv_inertial 8 --timeseries --checkpoint-every 300 --keep-checkpoints \
  --grid trap.theta=100:140:10 --grid tau=20 --seeds 8 \
  -- --duration 900 --output.sample-every 2 --output.average-last 0.3333333333 --dynamics inertial
