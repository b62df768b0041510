#!/usr/bin/env bash
# (e) sorting by activity in the experiment's cell (13 cm, scalloped rim) with
# a 70 deg trap: 150 persistent type-A rods (tau 20 s) and 225 type-A rods that
# differ only in their rotational noise, at three noise contrasts (tau 5, 1,
# 0.2 s), 600 s each, dt 0.02 s, seed 1. Time series -> purity(t).
source "$(dirname "$0")/common.sh"
mkdir -p "$DATA/sorting"
for taub in 5 1 0.2; do
  out="$DATA/sorting/AA_tauB${taub}.csv"
  [ -f "$out" ] && continue
  "$ABRODS" --config "$ROOT/models/circular-cell.ini" --quiet --trap.theta 70 --species A,B \
    --A.tau 20 --B.tau "$taub" --A.count 150 --B.count 225 --dt 0.02 --duration 600 \
    --output.timeseries "$out" --output.summary "$DATA/sorting/AA_tauB${taub}_summary.csv"
done
# Type-A against run-and-tumble rods (3.5 mm, stepped): runs of mean 0.5 s at
# v = 0.34 cm/s, tumbles of mean 1 s (longer than the runs, as observed) with
# no propulsion, a new direction after each.
out="$DATA/sorting/A_RT.csv"
if [ ! -f "$out" ]; then
  "$ABRODS" --config "$ROOT/models/circular-cell.ini" --quiet --trap.theta 70 --species A,RT \
    --A.tau 20 --RT.shape rt --RT.tau inf --RT.run-time 0.5 --RT.tumble-time 1 \
    --A.count 150 --RT.count 225 --dt 0.02 --duration 600 \
    --output.timeseries "$out" --output.summary "$DATA/sorting/A_RT_summary.csv"
fi
"$PY" "$ROOT/docs/plots/plot_purity.py" "$FIG/purity_A_RT.png" "$out" A --rest
for taub in 5 1 0.2; do
  "$PY" "$ROOT/docs/plots/plot_purity.py" "$FIG/purity_AA_tauB${taub}.png" \
    "$DATA/sorting/AA_tauB${taub}.csv" A --rest
done
