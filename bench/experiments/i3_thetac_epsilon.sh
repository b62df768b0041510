#!/usr/bin/env bash
# (i3) theta_c(epsilon) at 5 deg steps around each threshold (issue 12, step
# 4: ">= 8 seeds at 5 deg steps around the threshold"), with the flags of
# (i2) (kick noise with impact friction, 900 s, overlaps, end checkpoints).
# WINDOWS lists epsilon:first:last angles (deg), comma-separated; each window
# is swept at 5 deg steps with 8 seeds into a workdir of its epsilon
# (thetac_eps<epsilon>_19l.d), so that a window widened later reuses every
# run already made. The default
# windows bracket where (i2)'s first seeds put the threshold (epsilon 0.7:
# ~110 deg; 0.6: above 120; 0.8: below 60): set them from (i2)'s full table
# before running. TURN_SWEEP= sets engine.turn-sweep (cm) if (h3) shows the
# default's contacts matter.
# Resumable; shard k holds seed k+1 of every point of a window.
source "$(dirname "$0")/common.sh"
extra=()
[ -n "${TURN_SWEEP:-}" ] && extra=(--engine.turn-sweep "$TURN_SWEEP")
IFS=, read -r -a windows <<< "${WINDOWS:-0.65:115:140,0.7:105:135,0.75:60:115}"
for w in "${windows[@]}"; do
  IFS=: read -r eps first last <<< "$w"
  sharded_sweep "thetac_eps${eps}${TURN_SWEEP:+_sweep$TURN_SWEEP}_19l" 8 --timeseries --checkpoint-every 300 --keep-checkpoints \
    --grid "epsilon=$eps" --grid "trap.theta=$first:$last:5" --seeds 8 \
    -- --tau inf --kick-persistence friction --duration "${DURATION:-900}" --output.sample-every 2 \
       --output.average-last 0.3333333333 --output.overlaps true "${extra[@]}"
done
