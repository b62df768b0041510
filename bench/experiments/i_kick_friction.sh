#!/usr/bin/env bash
# (i) The paper's kick noise itself (issue 12, step 4): eta(theta) against
# epsilon with impact friction (kick-persistence = friction, the paper's
# rod-base mu_b 0.03 and e_b 0.1; docs/noise-models.md), no other rotational
# noise (tau inf), in the paper's periodic box, 900 s per run, 8 seeds. The
# epsilon values bracket where the friction model's persistence falls
# through the trap's scale: 0.3 (tau 32 s), 0.4 (6 s), 0.5 (1.6 s), 0.6.
# Resumable; shard k holds seed k+1 of every point, so a whole grid exists
# after each shard. Refine to 5 deg steps around the threshold once the
# coarse grid shows where it is.
source "$(dirname "$0")/common.sh"
sharded_sweep kick_friction_19l 8 --timeseries --checkpoint-every 300 \
  --grid epsilon=0.3,0.4,0.5,0.6 --grid trap.theta=60,80,100,120,140 --seeds 8 \
  -- --tau inf --kick-persistence friction --duration 900 --output.sample-every 2 \
     --output.average-last 0.3333333333
"$THETAC" "$DATA/kick_friction_19l.csv" --param epsilon --out "$DATA/thetac_kick_friction_19l.csv"
