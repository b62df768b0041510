#!/usr/bin/env bash
# (c, d) theta_c against the rotational noise D_r = 1/tau (persistence tau):
# tau = 1, 2, 5, 10, 50 s here and 20 s from sweep (a), theta 20..140 deg in
# 20 deg steps, 2 seeds, dt 0.02 s, 300 s per run; then theta_c with a
# bootstrap interval, and the theory's fit of D_eff and alpha, drawn over the
# points. Shard k/2 holds seed k+1 of every point (see a_eta_theta.sh).
source "$(dirname "$0")/common.sh"
sharded_sweep thetac_tau 2 --grid tau=1,2,5,10,50 --grid trap.theta=20:140:20 --seeds 2 \
  -- --dt 0.02 --duration 300
"$THETAC" "$DATA/thetac_tau.csv" "$DATA/eta_theta_19l.csv" --param tau --out "$DATA/thetac_vs_tau.csv"
"$PY" "$ROOT/docs/plots/plot_thetac_fit.py" "$FIG/thetac_tau.png" "$DATA/thetac_vs_tau.csv" --alpha 2
