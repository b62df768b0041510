#!/usr/bin/env bash
# Deep contacts inside jammed plugs (docs/model.md, "Fast-turning rods"): one
# seed of (i2)'s epsilon = 0.7, 100 deg point (kick noise with impact
# friction), sampled every 2 s with the contacts' depths, under settings that
# change how a split step is solved:
#   default            3 parts x 8 substeps, contacts at 150 Hz (2700 s)
#   substeps=48        3 x 16, 300 Hz (2700 s: the plug grows to brim-full)
#   sweep=0.035,part=1 6 x 4, 150 Hz (900 s; as builds before engine.part-substeps)
#   sweep=0.035        6 x 8, 150 Hz (900 s)
#   sweep=0.035,substeps=48  6 x 8, 300 Hz (900 s)
# No checkpoints, so that the 2700 s runs' first 900 s are the 900 s runs'
# trajectory at those settings. One core, ~15 CPU-minutes; a run whose series
# exists is skipped. Read with
#   bench/experiments/overlap_tails.py docs/data/plug_contacts.d --eta-above 0.2 --until 900
# (and --by-eta 0.1 for the tail against the plug's size).
source "$(dirname "$0")/common.sh"
W="$ROOT/docs/data/plug_contacts.d"
mkdir -p "$W"
base=(--seed 1 --tau inf --kick-persistence friction --epsilon 0.7 --trap.theta 100
      --output.sample-every 2 --output.overlaps true --quiet --threads 1)
# run NAME FLAGS...: NAME.ts.csv.gz in $W, written whole or not at all.
run() {
  local name=$1 out="$W/$1.ts.csv.gz"
  shift
  if [ -e "$out" ]; then return; fi
  if [ -n "${STATUS:-}" ]; then echo "plug_contacts: $name to run"; return; fi
  "$BINARY" "${base[@]}" "$@" --output.timeseries "$W/$name.tmp.csv" > "$W/$name.log" 2>&1
  gzip -c "$W/$name.tmp.csv" > "$out.tmp"
  mv "$out.tmp" "$out"
  rm -f "$W/$name.tmp.csv"
}
run "config=default" --duration 2700
run "config=substeps48" --duration 2700 --substeps 48
run "config=sweep0.035-part1" --duration 900 --engine.turn-sweep 0.035 --engine.part-substeps 1
run "config=sweep0.035" --duration 900 --engine.turn-sweep 0.035
run "config=sweep0.035-substeps48" --duration 900 --engine.turn-sweep 0.035 --substeps 48
