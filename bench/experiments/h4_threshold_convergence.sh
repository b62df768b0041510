#!/usr/bin/env bash
# (h4) Contact convergence at the threshold (issue 12, step 1): (h) showed eta(theta) at
# 100-140 deg independent of the contact accuracy at tau = 20 s, a noise with no threshold in
# range, and (h3) halved the turn sweep at epsilon = 0.7-0.8 over 600-900 s. Here the two
# settings of (h), one step up in accuracy each (48 substeps instead of 24; dt 0.01 s instead
# of 0.02 s), at the all-or-nothing step of (i3) at epsilon = 0.7 (kick noise with impact
# friction, 125-135 deg, where the count falls from 6/8 to 0/8 filled), with (i3)'s flags,
# 8 seeds, 2700 s. The default setting's runs are (i3)'s (thetac_eps0.7_19l.d): run this with
# BINARY=/tmp/abrods-a21c0cc/abrods, the build of those runs. SETTINGS picks the settings
# (substeps48 dt001 by default). Resumable; shard k holds seed k+1 of every point (SHARDS=A-B
# for some seeds). 1.7 core-hours for substeps48 and 1.4 for dt001 (the sums of wall_s, a21c0cc build).
source "$(dirname "$0")/common.sh"
declare -A FLAGS=([substeps48]="--substeps 48" [dt001]="--dt 0.01")
for s in ${SETTINGS:-substeps48 dt001}; do
  [ -n "${FLAGS[$s]:-}" ] || { echo "SETTINGS: no setting '$s' (give substeps48, dt001)" >&2; exit 2; }
  # shellcheck disable=SC2086
  sharded_sweep "thetac_eps0.7_${s}_19l" 8 --timeseries --checkpoint-every 300 --keep-checkpoints \
    --grid epsilon=0.7 --grid trap.theta=125:135:5 --seeds 8 \
    -- --tau inf --kick-persistence friction --duration "${DURATION:-2700}" --output.sample-every 2 \
       --output.average-last 0.3333333333 --output.overlaps true ${FLAGS[$s]}
done
