#!/usr/bin/env bash
# (g) sweep (c, d) again with the bullet outline of (f): theta_c against the
# persistence tau = 1, 2, 5, 10, 50 s (and 20 s from f_bullet.sh), theta 40,
# 60, 80, 100, 110, 120, 130, 140 deg, 4 seeds, dt 0.02 s, 300 s per run;
# then theta_c with a bootstrap interval and the theory's fit drawn over it.
# Shard k/4 holds seed k+1 of every point.
source "$(dirname "$0")/common.sh"
sharded_sweep thetac_tau_bullet 4 --grid tau=1,2,5,10,50 --grid trap.theta=40:100:20,110:140:10 --seeds 4 \
  -- --dt 0.02 --duration 300 --shape bullet --step 0.6
"$THETAC" "$DATA/thetac_tau_bullet.csv" "$DATA/eta_theta_bullet_19l.csv" --param tau \
  --out "$DATA/thetac_vs_tau_bullet.csv"
"$PY" "$ROOT/docs/plots/plot_thetac_fit.py" "$FIG/thetac_tau_bullet.png" "$DATA/thetac_vs_tau_bullet.csv" --alpha 2
