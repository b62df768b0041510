#!/usr/bin/env bash
# (l) from the filled side: does a full trap stay full? In the box family of
# l_thetac_parts.sh (fill 1.2, larger boxes: lower phi) the runs that start
# from an empty trap are still filling at their end (relaxation.py: T of
# 3000-7000 s in the 12.285 cm box, longer than the runs), so an empty trap
# at the end does not yet say the angle is above theta_c. Here the same
# points start with the trap full, carried from a filled run at the same
# angle in the paper's box by plug_start.py (the bulk rods the target's own
# random placement, clear of the trap). Above theta_c a full trap empties;
# below it stays full: with the runs from empty this brackets theta_c from
# both sides, and where both end at the same eta the point is stationary.
#   1. the sources, made again here (their checkpoints are not kept):
#      80-120 deg: (i2)'s epsilon = 0.7 runs, 2700 s, end checkpoints kept
#        (plug_sources_19l.d; on the a21c0cc build these are (i2)'s own runs,
#        row for row; seeds past 4 are (i2)'s flags with those seeds);
#        fill 1.2 gives the same rod count in every box;
#      140 deg: the paper's box fills there only with more rods: the fill 2.4
#        run of seed 4 ((l)'s fill family: of its 4 seeds the one full from
#        1200 s on, eta 0.84-0.96), its states at 1800, 2100, ... s (1500 +
#        300 s x seed) standing for seeds 1, 2, ... (plug_sources_140_19l/;
#        one run's states 300 s apart, so less independent than separate
#        runs; the run is extended by resuming its last state);
#   2. one placement per point and seed (plugs_box<side>_19l/, committed, so
#      the runs can be made again without the checkpoints);
#   3. the runs, with the box family's flags and seeds, DURATION long (2700 s
#      unless given): a full trap need not fill, only empty, and above
#      theta_c the paper's box empties a plug within minutes (escapes per
#      filled hour, LETABLE). A longer DURATION extends the runs from their
#      end checkpoints.
# SIDES (default 12.285 17.55; 8.685 is the paper's box) and THETAS (a comma
# list of 80, 100, 120 and 140; all four unless given) pick the points, SEEDS
# (default 4) how many seeds each has: a larger SEEDS adds seeds to the runs
# already made, with a source and a placement each.
# RADII (cm, default "inf": the whole plug) cuts each plug to its rods within
# that distance of the apex (plug_start.py --radius), for the plug-size test:
# does dN/dt depend on the plug's size, as the theory's 1/r balance says it
# does not (plug_growth.py)? A radius R has its own placements and workdir,
# plugs_box<side>_r<R>_19l/ and thetac_box<side>_plug_r<R>_19l.d. FLUX=1 adds
# output.trap-flux (the rods entering and leaving the trap, joining and quitting the plug
# between samples: influx and expulsion apart) to the runs; it needs a build
# with that key (after a21c0cc; the series it shares with a21c0cc's are the
# same, docs/data/provenance.md). EXCHANGE=1 adds output.plug-exchange (each rod's visit to the
# plug counted once: arrivals on it and escapes from it without the rest-speed flicker that
# dominates joined and released); it needs a build with that key (after 35b070a). FLUX and
# EXCHANGE are among a workdir's recorded flags: a radius whose runs were begun without
# them is refused with them (and the other way round), so they serve new radii; RUN_TAG
# (e.g. _x) names another workdir for the same placements, thetac_box<side>_plug_r<R><RUN_TAG>_19l.d,
# to run them again with other outputs (the same trajectories: read one workdir or the other,
# never both). MARGIN=M adds output.plug-exchange-margin M (cm) with EXCHANGE=1.
# SPEED=V (cm/s) runs the plugs at rod speed V instead of 0.34, at the v family's dt
# (l_thetac_parts.sh: 0.02 s where the bound 0.0294 s x 0.34 / V allows it, else 0.01 s), in
# thetac_box<side>_plug<r>_v<V><RUN_TAG>_19l.d: does a full trap stay full at a speed where an
# empty one does not fill? The placements are the same (positions and angles only).
# Resumable; shard k holds seed k+1 of every point.
source "$(dirname "$0")/common.sh"
cd "$ROOT"  # the placement template is recorded in the workdir: a path relative to the tree
thetas="${THETAS:-80,100,120,140}"
seeds="${SEEDS:-4}"
if ! [[ "$seeds" =~ ^[1-9][0-9]*$ ]]; then
  echo "l_plug_start.sh: SEEDS=$seeds: give a whole number of seeds >= 1" >&2
  exit 2
fi
speed=() vtag=""
if [ -n "${SPEED:-}" ]; then
  if ! [[ "$SPEED" =~ ^[0-9]*\.?[0-9]+$ ]] || awk -v v="$SPEED" 'BEGIN { exit !(v <= 0) }'; then
    echo "l_plug_start.sh: SPEED=$SPEED: give the rod speed in cm/s, a number > 0" >&2
    exit 2
  fi
  speed=(--grid "v=$SPEED")
  vtag="_v$SPEED"
fi
data=docs/data/sweeps
i2_thetas=()
for theta in ${thetas//,/ }; do
  case $theta in
    80 | 100 | 120) i2_thetas+=("$theta") ;;
    140) ;;
    *) echo "l_plug_start.sh: THETAS=$thetas: give a comma list of 80, 100, 120 and 140" \
         "(the angles with a full trap to start from)" >&2
       exit 2 ;;
  esac
done
# All three sources, whichever are asked for: their CSV (committed) keeps every row, and
# finished sources are reused, not run again.
if [ ${#i2_thetas[@]} -gt 0 ]; then
  sharded_sweep plug_sources_19l 4 --timeseries --checkpoint-every 300 --keep-checkpoints \
    --grid epsilon=0.7 --grid "trap.theta=80,100,120" --seeds "$seeds" -- --tau inf \
    --kick-persistence friction --duration 2700 --output.sample-every 2 \
    --output.average-last 0.3333333333 --output.overlaps true
fi
src140="$data/plug_sources_140_19l"
# The fill family's flags (l_thetac_parts.sh) and checkpoint cadence, so that each state is
# that run's: a resumed run continues exactly (docs/model.md "Checkpoints").
if [[ ",$thetas," == *,140,* ]] && [ -z "${STATUS:-}" ]; then
  mkdir -p "$src140"
  [ -f "$src140/t1800.ckpt" ] || "$BINARY" --quiet --seed 4 --tau inf --kick-persistence friction \
    --epsilon 0.7 --output.sample-every 2 --output.average-last 0.3333333333 --trap.theta 140 \
    --fill 2.4 --duration 1800 --output.checkpoint "$src140/t1800.ckpt" --output.checkpoint-every 300 \
    --output.timeseries ""
  last=$((1500 + 300 * seeds))
  [ "$last" -ge 2700 ] || last=2700
  prev=1800
  for ((t = 2100; t <= last; t += 300)); do
    if [ ! -f "$src140/t$t.ckpt" ]; then
      cp "$src140/t$prev.ckpt" "$src140/t$t.ckpt.part"
      # The series of the whole run, kept at 2700 s and at its end only (the checkpoints carry it).
      series=""
      [ "$t" != 2700 ] && [ "$t" != "$last" ] || series="$src140/t$t.ts.csv"
      "$BINARY" --quiet --resume "$src140/t$t.ckpt.part" --output.checkpoint "$src140/t$t.ckpt.part" \
        --duration "$t" --output.timeseries "$series"
      mv "$src140/t$t.ckpt.part" "$src140/t$t.ckpt"
    fi
    prev=$t
  done
fi
# source THETA SEED: the checkpoint whose plug the run THETA, SEED starts from.
source_of() {
  if [ "$1" = 140 ]; then
    echo "$src140/t$((1500 + 300 * $2)).ckpt"
  else
    echo "$data/plug_sources_19l.d/epsilon=0.7,trap.theta=$1,seed=$2.end.ckpt"
  fi
}
noise=(--tau inf --kick-persistence friction --epsilon 0.7)
[ -z "${FLUX:-}" ] || noise+=(--output.trap-flux true)
[ -z "${EXCHANGE:-}" ] || noise+=(--output.plug-exchange true)
[ -z "${MARGIN:-}" ] || noise+=(--output.plug-exchange-margin "$MARGIN")
[ -z "$vtag" ] || noise+=(--dt "$(speed_dt "$SPEED")")
for side in ${SIDES:-12.285 17.55}; do
  for radius in ${RADII:-inf}; do
    tag="" cut=()
    [ "$radius" = inf ] || { tag="_r$radius"; cut=(--radius "$radius"); }
    plugs="$data/plugs_box${side}${tag}_19l"
    if [ -z "${STATUS:-}" ]; then
      mkdir -p "$plugs"
      for theta in ${thetas//,/ }; do
        for ((seed = 1; seed <= seeds; seed++)); do
          f="$plugs/theta=$theta,seed=$seed.csv"
          [ -f "$f" ] || PYTHONPATH="$ROOT/build" $PY bench/experiments/plug_start.py \
            "$(source_of "$theta" "$seed")" box_side="$side" trap_theta="$theta" seed="$seed" "${cut[@]}" --out "$f"
        done
      done
    fi
    flags=(--duration "${DURATION:-2700}" --output.sample-every 2 --output.average-last 0.3333333333 "${noise[@]}"
           --placement file --placement-file "$plugs/theta={trap.theta},seed={seed}.csv")
    run="thetac_box${side}_plug${tag}${vtag}${RUN_TAG:-}_19l"
    sharded_sweep "$run" 4 --timeseries --checkpoint-every 300 --keep-checkpoints \
      --grid "trap.theta=$thetas" --grid "box.side=$side" "${speed[@]}" --seeds "$seeds" -- "${flags[@]}"
    # The merged CSV holds THETAS' runs only: collected again over every angle with placements,
    # so that a later call with other THETAS keeps the earlier angles' rows.
    all=""
    [ -n "${STATUS:-}" ] || all=$(ls "$plugs" | sed -n 's/^theta=\([0-9]*\),seed=1\.csv$/\1/p' | sort -n | paste -sd,)
    if [ -n "$all" ] && [ "$all" != "$thetas" ]; then
      "$SWEEP" --collect --binary "$BINARY" --workdir "$DATA/$run.d" \
        --grid "trap.theta=$all" --grid "box.side=$side" "${speed[@]}" --seeds "$seeds" \
        --out "$DATA/$run.csv" -- "${flags[@]}"
    fi
  done
done
