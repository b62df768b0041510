#!/usr/bin/env bash
# (i2) Kick noise beyond (i), to where trapping disappears (issue 12, step 4):
# epsilon = 0.7 and 0.8 cm^-1 with impact friction (persistence ~0.2 s and
# ~0.1 s, docs/noise-models.md), the flags of (i) otherwise, with the contact
# overlaps in every time series (overlap_p90, overlap_max): rods this noisy
# turn ~0.4 rad per step, beyond what the step bound covers (docs/model.md,
# "Time step"), so whether their contacts stay hard is measured, not assumed.
# Resumable; shard k holds seed k+1 of every point.
source "$(dirname "$0")/common.sh"
sharded_sweep kick_friction_strong_19l 8 --timeseries --checkpoint-every 300 \
  --grid epsilon=0.7,0.8 --grid trap.theta=60,80,100,120,140 --seeds 8 \
  -- --tau inf --kick-persistence friction --duration 900 --output.sample-every 2 \
     --output.average-last 0.3333333333 --output.overlaps true
