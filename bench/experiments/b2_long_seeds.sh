#!/usr/bin/env bash
# (b2) The paper's long runs with statistics (issue 12, step 6): 2700 s at
# 115, 120, 125 and 130 deg in the paper's periodic box, tau 20 s, 4 seeds
# each, time series kept; each attempt's success or failure (a fill that
# lasts, an escape) is counted from the series by plug_events.py, as the
# paper counts its attempts. Resumable and checkpointed; shard k holds seed
# k+1 of every angle.
source "$(dirname "$0")/common.sh"
sharded_sweep long_19l 4 --timeseries --checkpoint-every 300 \
  --grid trap.theta=115,120,125,130 --grid tau=20 --seeds 4 \
  -- --duration 2700 --output.sample-every 5 --output.average-last 0.3333333333
