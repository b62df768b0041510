#!/usr/bin/env bash
# (b) the paper's long runs: eta(t) over 2700 s (45 min) at 115, 120, 125 and
# 130 deg in the periodic box (19.3 rod lengths, phi_r/F = 1.2), tau 20 s,
# dt 0.02 s, seed 1.
source "$(dirname "$0")/common.sh"
mkdir -p "$DATA/long"
for th in 115 120 125 130; do
  out="$DATA/long/eta_t_${th}.csv"
  [ -f "$out" ] && continue
  "$ABRODS" --quiet --trap.theta "$th" --tau 20 --dt 0.02 --duration 2700 \
    --output.sample-every 5 --output.timeseries "$out"
done
"$PY" "$ROOT/docs/plots/plot_eta_t.py" "$FIG/eta_t_long.png" "$DATA"/long/eta_t_1{15,20,25,30}.csv
