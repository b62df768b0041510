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
for taub in 5 1 0.2; do
  "$PY" "$ROOT/docs/plots/plot_purity.py" "$FIG/purity_AA_tauB${taub}.png" \
    "$DATA/sorting/AA_tauB${taub}.csv" A --rest
done
