#!/usr/bin/env bash
# (h4) at 130 deg with 8 more seeds (9-16) per setting: at dt 0.01 s the count there was 3/8
# filled against 6/8 at the default (p = 0.31, docs/experiments/contact-convergence-with-noise.md), too few runs to say
# whether the finer step moves the all-or-nothing step. The default setting's seeds 1-8 are
# (i3)'s (thetac_eps0.7_19l.d), dt 0.01 s's are (h4)'s (thetac_eps0.7_dt001_19l.d); seeds 9-16
# go into workdirs of their own, so that (i3)'s and (h4)'s tables keep their 8 seeds. (i3)'s
# flags, 2700 s, on the a21c0cc build: BINARY=/tmp/abrods-a21c0cc/abrods. SETTINGS picks
# the settings (default dt001 by default). 0.56 core-hours as measured (125 s and 180 s per run).
# Resumable; shard k holds seed k+9.
source "$(dirname "$0")/common.sh"
declare -A FLAGS=([default]="" [dt001]="--dt 0.01")
for s in ${SETTINGS:-default dt001}; do
  [ -n "${FLAGS[$s]+set}" ] || { echo "SETTINGS: no setting '$s' (give default, dt001)" >&2; exit 2; }
  # shellcheck disable=SC2086
  sharded_sweep "thetac_eps0.7_130_seeds9-16_${s}_19l" 8 --timeseries --checkpoint-every 300 --keep-checkpoints \
    --grid epsilon=0.7 --grid trap.theta=130 --seeds 8 --seed0 9 \
    -- --tau inf --kick-persistence friction --duration "${DURATION:-2700}" --output.sample-every 2 \
       --output.average-last 0.3333333333 --output.overlaps true ${FLAGS[$s]}
done
