#!/usr/bin/env bash
# (h3) Contact convergence where the threshold is (issue 12, step 1, at the
# noise of step 4): the kick noise of (i2) at epsilon = 0.7 and 0.8 cm^-1
# (persistence ~0.2 and ~0.1 s, where theta_c enters the swept angles), its
# grid (60..140 deg, 8 seeds, 900 s), with the turn sweep halved
# (--engine.turn-sweep 0.035 cm, twice the Box2D steps per step). At the
# default 0.07 cm the worst contact of these rods reaches 0.4 mm in a 900 s
# run (their (i2) time series, overlap_max), twice the 0.2 mm target; 0.035 cm
# holds it at 0.14 mm at 1.6x the cost (a 200 s run at epsilon 0.8, 100 deg,
# docs/experiments/contact-convergence-with-noise.md). Compared with (i2)'s runs at the default, which are
# the same flags but for the turn sweep. EPSILONS= to run a subset.
# Resumable; shard k holds seed k+1 of every point; end checkpoints kept.
source "$(dirname "$0")/common.sh"
sharded_sweep kick_strong_sweep035_19l 8 --timeseries --checkpoint-every 300 --keep-checkpoints \
  --grid "epsilon=${EPSILONS:-0.7,0.8}" --grid trap.theta=60,80,100,120,140 --seeds 8 \
  -- --tau inf --kick-persistence friction --duration "${DURATION:-900}" --output.sample-every 2 \
     --output.average-last 0.3333333333 --output.overlaps true --engine.turn-sweep 0.035
