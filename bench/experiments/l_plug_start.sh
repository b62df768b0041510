#!/usr/bin/env bash
# (l) from the filled side: does a full trap stay full? In the box family of
# l_thetac_parts.sh (fill 1.2, larger boxes: lower phi) the runs that start
# from an empty trap are still filling at their end (relaxation.py: T of
# 3000-7000 s in the 12.285 cm box, longer than the runs), so an empty trap
# at the end does not yet say the angle is above theta_c. Here the same
# points start with the trap full: the plug of (i2)'s epsilon = 0.7 run at
# the same angle and seed in the paper's box (filled at 80-120 deg, eta ~0.85;
# the same rod count, as fill 1.2 fixes it by the trap), carried into the
# larger box by plug_start.py, the bulk rods the target's own random
# placement clear of the trap. Above theta_c a full trap empties; below it
# stays full: with the runs from empty this brackets theta_c from both sides,
# and where both end at the same eta the point is stationary.
#   1. the sources: (i2)'s flags at epsilon = 0.7, 2700 s, end checkpoints
#      kept (plug_sources_19l.d; with the a21c0cc build these are (i2)'s own
#      runs: their rows are compared with kick_friction_strong_19l.csv);
#   2. one placement per point and seed (plugs_box<side>_19l/, committed, so
#      the runs can be made again without the checkpoints);
#   3. the runs, with the box family's flags and seeds, DURATION long (2700 s
#      unless given): a full trap need not fill, only empty, and above
#      theta_c the paper's box empties a plug within minutes (escapes per
#      filled hour, LETABLE). A longer DURATION extends the runs from their
#      end checkpoints.
# SIDES (default 12.285 17.55), THETAS (a comma list, default 80,100,120) pick the points.
# Resumable; shard k holds seed k+1 of every point.
source "$(dirname "$0")/common.sh"
cd "$ROOT"  # the placement template is recorded in the workdir: a path relative to the tree
thetas="${THETAS:-80,100,120}"
case $thetas in
  *:*) echo "l_plug_start.sh: THETAS=$thetas: give a comma list of angles (one placement each)" >&2
       exit 2 ;;
esac
data=docs/data/sweeps
sharded_sweep plug_sources_19l 4 --timeseries --checkpoint-every 300 --keep-checkpoints \
  --grid epsilon=0.7 --grid "trap.theta=$thetas" --seeds 4 -- --tau inf --kick-persistence friction \
  --duration 2700 --output.sample-every 2 --output.average-last 0.3333333333 --output.overlaps true
noise=(--tau inf --kick-persistence friction --epsilon 0.7)
for side in ${SIDES:-12.285 17.55}; do
  plugs="$data/plugs_box${side}_19l"
  if [ -z "${STATUS:-}" ]; then
    mkdir -p "$plugs"
    for theta in ${thetas//,/ }; do
      for seed in 1 2 3 4; do
        f="$plugs/theta=$theta,seed=$seed.csv"
        [ -f "$f" ] || PYTHONPATH="$ROOT/build" $PY bench/experiments/plug_start.py \
          "$data/plug_sources_19l.d/epsilon=0.7,trap.theta=$theta,seed=$seed.end.ckpt" \
          box_side="$side" trap_theta="$theta" seed="$seed" --out "$f"
      done
    done
  fi
  sharded_sweep "thetac_box${side}_plug_19l" 4 --timeseries --checkpoint-every 300 --keep-checkpoints \
    --grid "trap.theta=$thetas" --grid "box.side=$side" --seeds 4 \
    -- --duration "${DURATION:-2700}" --output.sample-every 2 --output.average-last 0.3333333333 "${noise[@]}" \
    --placement file --placement-file "$plugs/theta={trap.theta},seed={seed}.csv"
done
