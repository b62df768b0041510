#!/usr/bin/env bash
# (f) sweep (a) again with the bullet outline (full width over the rear 60 %,
# then a pointed nose), the outline that gives the paper's smectic layers and
# tilt wall where the default linear taper forms rosettes (docs/experiments/engine-2.4.1-record.md,
# "The rods' outline decides the trapped state's order"): theta 20..140 deg in
# 10 deg steps plus 115 and 125, tau 20 s, 4 seeds, dt 0.02 s, 300 s per run,
# in the paper's 19.3l box. Shard k/4 holds seed k+1 of every angle.
source "$(dirname "$0")/common.sh"
sharded_sweep eta_theta_bullet_19l 4 --grid trap.theta=20:140:10,115,125 --grid tau=20 --seeds 4 \
  -- --dt 0.02 --duration 300 --shape bullet --step 0.6
"$THETAC" "$DATA/eta_theta_bullet_19l.csv" --param tau --out "$DATA/thetac_eta_theta_bullet_19l.csv"
"$PY" "$ROOT/docs/plots/plot_eta_theta.py" "$FIG/eta_theta_bullet.png" "$DATA/eta_theta_bullet_19l.csv"
