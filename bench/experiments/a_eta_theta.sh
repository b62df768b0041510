#!/usr/bin/env bash
# (a) eta versus theta, 20..140 deg in 10 deg steps plus 115 and 125, in the
# paper's periodic box (19.3 rod lengths; wider traps do not fit it), 3 seeds,
# persistent rods (tau 20 s), dt 0.02 s, 300 s per run (eta averaged over the
# last 150 s). Resumable: finished runs are kept in $DATA/eta_theta_19l.d.
# Shard k/3 holds seed k+1 of every angle, so the shards run one after the
# other give a whole curve after the first third of the time.
source "$(dirname "$0")/common.sh"
sharded_sweep eta_theta_19l 3 --grid trap.theta=20:140:10,115,125 --grid tau=20 --seeds 3 \
  -- --dt 0.02 --duration 300
"$THETAC" "$DATA/eta_theta_19l.csv" --param tau --out "$DATA/thetac_eta_theta_19l.csv"
"$PY" "$ROOT/docs/plots/plot_eta_theta.py" "$FIG/eta_theta.png" "$DATA/eta_theta_19l.csv"
