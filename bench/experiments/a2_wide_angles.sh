#!/usr/bin/env bash
# (a, continued) the widest traps do not fit the 19.3l box (a 150 deg trap
# spans 8.8 cm): 130..160 deg in the paper's larger box (39 rod lengths,
# same phi_r/F = 1.2, hence the same rod count and a 4x more dilute bulk),
# tau 20 s, dt 0.02 s, 300 s per run. Shard k/2 holds seed k+1.
source "$(dirname "$0")/common.sh"
sharded_sweep eta_theta_39l 2 --grid trap.theta=130:160:10 --grid tau=20 --grid box.side=17.55 --seeds 2 \
  -- --dt 0.02 --duration 300
