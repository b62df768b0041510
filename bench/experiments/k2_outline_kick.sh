#!/usr/bin/env bash
# (k2) The rod's outline at the noise where the model has a threshold (issue
# 12, step 2): (k) at tau = 20 s finds no threshold up to 140 deg for the
# taper or the bullet, so the outlines are compared where (i2) found one,
# kick noise epsilon = 0.7 cm^-1 with impact friction (persistence ~0.2 s),
# with (i2)'s flags: 60..140 deg in 20 deg steps, 8 seeds, 2700 s (about 3
# relaxation times of the filling there, (i2) I2RTABLE), overlaps and end
# checkpoints kept. The taper's runs are (i2)'s epsilon = 0.7 rows
# (kick_friction_strong_19l.d, the a21c0cc build: run this with
# BINARY=/tmp/abrods-a21c0cc/abrods so that the three outlines share a
# build). Resumable; shard k holds seed k+1 of every point. About 4 core-hours;
# SHARDS=0-3 runs seeds 1-4 (about 2), the others later.
source "$(dirname "$0")/common.sh"
common=(--timeseries --checkpoint-every 300 --keep-checkpoints --grid trap.theta=60:140:20 --seeds 8
        -- --tau inf --kick-persistence friction --epsilon 0.7 --duration "${DURATION:-2700}"
        --output.sample-every 2 --output.average-last 0.3333333333 --output.overlaps true)
sharded_sweep outline_bullet_kick07_19l 8 "${common[@]}" --shape bullet --step 0.6
sharded_sweep outline_rounded_kick07_19l 8 "${common[@]}" --shape rounded
