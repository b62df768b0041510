#!/usr/bin/env bash
# (h) Contact convergence near the transition (issue 12, step 1): eta(theta)
# at 100..140 deg in the paper's periodic box (19.3 rod lengths), persistent
# rods (tau 20 s, tuned: the paper's 0.16 s does not trap), 900 s per run,
# 8 seeds, at the default accuracy (dt 0.02 s, 24 substeps) and one step
# finer in contacts (48 substeps; hertz follows the substeps, auto) or in dt
# (0.01 s). The summary averages the last third; each run's time series is
# kept (--timeseries) so that the middle and last thirds can be compared
# (stationarity, bench/experiments/stationarity.py).
#
# Resumable: shard k holds seed k+1 of every angle, and the settings take
# turns shard by shard, so that all settings have equal seeds whenever the
# script stops. BINARY=path runs a copy of abrods (so that a rebuild during
# the sweep cannot change it); SETTINGS="default substeps48" picks settings.
source "$(dirname "$0")/common.sh"
SETTINGS="${SETTINGS:-default substeps48 dt001}"
SHARDS=8
declare -A FLAGS=(
  [default]=""
  [substeps48]="--substeps 48"
  [dt001]="--dt 0.01"
)
COMMON=(--grid trap.theta=100:140:10 --grid tau=20 --seeds $SHARDS
        -- --duration 900 --output.sample-every 2 --output.average-last 0.3333333333)
if [ -n "${STATUS:-}" ]; then
  for s in $SETTINGS; do
    # shellcheck disable=SC2086
    "$SWEEP" --status --workdir "$DATA/conv_$s.d" --out "$DATA/conv_$s.csv" "${COMMON[@]}" ${FLAGS[$s]}
  done
  exit 0
fi
for ((k = 0; k < SHARDS; k++)); do
  for s in $SETTINGS; do
    # shellcheck disable=SC2086
    "$SWEEP" --binary "$BINARY" --jobs "$JOBS" --timeseries --quiet \
      --workdir "$DATA/conv_$s.d" --shard "$k/$SHARDS" --out "$DATA/conv_$s.part$k.csv" \
      "${COMMON[@]}" ${FLAGS[$s]}
  done
done
for s in $SETTINGS; do
  parts=()
  for ((k = 0; k < SHARDS; k++)); do parts+=("$DATA/conv_$s.part$k.csv"); done
  "$SWEEP" --merge "${parts[@]}" --out "$DATA/conv_$s.csv"
  rm -f "${parts[@]}"
done
