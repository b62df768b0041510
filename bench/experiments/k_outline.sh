#!/usr/bin/env bash
# (k) The rod's outline decided by evidence (issue 12, step 2): eta(theta) at
# 60..140 deg in the paper's periodic box, tau 20 s, 900 s, 8 seeds, for the
# bullet (full width for 60 % of the length, then a nose) and the paper's
# simulated rod (a chain of shrinking discs as their rounded hull, `rounded`);
# the linear taper (the default) is conv_default.d of (h) at 100..140 and
# this script's own taper runs at 60 and 80 deg. Each run's summary carries
# the trapped state's order (trap_smectic, trap_tilt, trap_nematic) and the
# rod count at phi_r/F = 1.2 (rods). Resumable; shard k holds seed k+1.
source "$(dirname "$0")/common.sh"
common=(--timeseries --checkpoint-every 300 --grid trap.theta=60:140:20,110,130 --grid tau=20 --seeds 8
        -- --duration 900 --output.sample-every 2 --output.average-last 0.3333333333)
sharded_sweep outline_bullet_19l 8 "${common[@]}" --shape bullet --step 0.6
sharded_sweep outline_rounded_19l 8 "${common[@]}" --shape rounded
