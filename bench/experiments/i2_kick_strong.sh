#!/usr/bin/env bash
# (i2) Kick noise beyond (i), to where trapping disappears (issue 12, step 4),
# on a build with engine.turn-sweep (commit 211a0ba or later): epsilon = 0.5,
# 0.6, 0.7 and 0.8 cm^-1 with impact friction (persistence ~1.6, ~0.6, ~0.2
# and ~0.1 s, docs/noise-models.md), the flags of (i) otherwise, with the
# contact overlaps in every time series (overlap_p90, overlap_max). Rods this
# noisy turn fast enough that their steps are split (docs/model.md,
# "Fast-turning rods"); (i) ran 0.5 and 0.6 on a build without the split, so
# the two sweeps' shared points say whether the deep contacts it removes
# (0.39-0.62 mm unsplit at a 100 deg trap) change eta. Resumable; shard k
# holds seed k+1 of every point. Each run keeps its end checkpoint
# (--keep-checkpoints), so that points found not stationary at 900 s can be
# extended by running this script again with a longer duration (DURATION=1800).
# EPSILONS (comma-separated, default all four) extends only some, or adds
# others (e.g. EPSILONS=0.9 DURATION=10800: beyond 0.8 the persistence falls
# ~2x per 0.1 cm^-1 and the filling's relaxation time grows as 1/tau): the
# merged CSV is then collected from the whole workdir, the four and any added,
# every run at the length it has. THETAS (comma-separated, default all five) runs some angles
# first (THETAS=60,80,100: those where a strength's trapping is decided, all 8 seeds, before
# the wide traps); the whole workdir is collected all the same, and fill_tables.py reads a
# strength with (i2)'s four only once it has every angle and seed.
source "$(dirname "$0")/common.sh"
flags=(--tau inf --kick-persistence friction --duration "${DURATION:-900}" --output.sample-every 2
       --output.average-last 0.3333333333 --output.overlaps true)
grid=(--grid trap.theta=60,80,100,120,140 --seeds 8)
sharded_sweep kick_friction_strong_19l 8 --timeseries --checkpoint-every 300 --keep-checkpoints \
  --grid "epsilon=${EPSILONS:-0.5,0.6,0.7,0.8}" --grid "trap.theta=${THETAS:-60,80,100,120,140}" --seeds 8 \
  -- "${flags[@]}"
if [ -n "${EPSILONS:-}${THETAS:-}" ] && [ -z "${STATUS:-}" ]; then
  all=$(printf '%s\n' 0.5 0.6 0.7 0.8 ${EPSILONS//,/ } | sort -gu | paste -sd,)
  "$SWEEP" --collect --binary "$BINARY" --workdir "$DATA/kick_friction_strong_19l.d" \
    --grid "epsilon=$all" "${grid[@]}" --out "$DATA/kick_friction_strong_19l.csv" -- "${flags[@]}"
fi
