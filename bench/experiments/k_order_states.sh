#!/usr/bin/env bash
# (k)'s trapped states kept, for the order of the plug (issue 12, step 2): (k)'s runs
# at tau = 20 s (tuned) did not keep their end states, which trap_rosettes.py reads
# (how the rods' tips meet: the 2.4.1 record's rosettes against the paper's layers).
# (k)'s flags at 100 deg, where every outline's trap fills (KTABLE: eta 0.81-0.84),
# 4 seeds, 900 s, for the taper ((h)'s runs), the bullet and the disc chain, end
# checkpoints kept. Run with BINARY=/tmp/abrods-a21c0cc/abrods (the build of (k2)); (k)
# ran on fd14e00, which differs from it at float rounding for these persistent rods,
# so these are new realisations of (k)'s points, not copies. 12 runs, ~0.4 core-hours.
source "$(dirname "$0")/common.sh"
common=(--timeseries --checkpoint-every 300 --keep-checkpoints --grid trap.theta=100 --grid tau=20 --seeds 4
        -- --duration 900 --output.sample-every 2 --output.average-last 0.3333333333)
sharded_sweep order_taper_tau20_19l 4 "${common[@]}"
sharded_sweep order_bullet_tau20_19l 4 "${common[@]}" --shape bullet --step 0.6
sharded_sweep order_rounded_tau20_19l 4 "${common[@]}" --shape rounded
