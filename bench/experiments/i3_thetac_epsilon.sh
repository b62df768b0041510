#!/usr/bin/env bash
# (i3) theta_c(epsilon) at 5 deg steps around each threshold (issue 12, step
# 4: ">= 8 seeds at 5 deg steps around the threshold"), with the flags of
# (i2) (kick noise with impact friction, overlaps, end checkpoints).
# WINDOWS lists epsilon:first:last angles (deg), comma-separated; each window
# is swept at 5 deg steps with 8 seeds into a workdir of its epsilon
# (thetac_eps<epsilon>_19l.d), so that a window widened later reuses every
# run already made. Runs last DURATION (2700 s unless given: the filling's relaxation
# takes ~1000 s at these noises, (i2)). The default windows bracket what is
# known: epsilon 0.7 done at 115-140 (theta_c 131 deg); 0.8
# between 100 and 120 deg (its 2700 s runs, (i2y)); 0.75 between them; 0.65
# above 131 deg, up to the widest trap the 19.3-rod-length box holds (~145).
# TURN_SWEEP= sets engine.turn-sweep (cm).
# LONG=1 runs into thetac_eps<epsilon>_<DURATION>s_19l.d instead: runs longer than a
# workdir's finished ones cannot extend them without end checkpoints, which the
# 2700 s epsilon = 0.7 runs (thetac_eps0.7_19l.d) did not keep (issue 12's stationarity at the
# threshold: WINDOWS=0.7:115:140 DURATION=8100 LONG=1, 48 runs, 7.9 core-hours as measured,
# docs/experiments/long-runs.md I3LCTABLE).
# Resumable; shard k holds seed k+1 of every point of a window.
source "$(dirname "$0")/common.sh"
extra=()
[ -n "${TURN_SWEEP:-}" ] && extra=(--engine.turn-sweep "$TURN_SWEEP")
IFS=, read -r -a windows <<< "${WINDOWS:-0.8:95:125,0.75:105:135,0.65:125:145}"
for w in "${windows[@]}"; do
  IFS=: read -r eps first last <<< "$w"
  sharded_sweep "thetac_eps${eps}${TURN_SWEEP:+_sweep$TURN_SWEEP}${LONG:+_${DURATION:-2700}s}_19l" 8 --timeseries --checkpoint-every 300 --keep-checkpoints \
    --grid "epsilon=$eps" --grid "trap.theta=$first:$last:5" --seeds 8 \
    -- --tau inf --kick-persistence friction --duration "${DURATION:-2700}" --output.sample-every 2 \
       --output.average-last 0.3333333333 --output.overlaps true "${extra[@]}"
done
