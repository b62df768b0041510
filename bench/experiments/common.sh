# Shared by the experiment scripts: paths, the sweep tool, the plot interpreter.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
SWEEP="$ROOT/scripts/abrods-sweep"
THETAC="$ROOT/scripts/abrods-thetac"
ABRODS="$ROOT/build/src/abrods"
DATA="$ROOT/docs/data/sweeps"
FIG="$ROOT/docs/figures"
PY=/usr/bin/python3   # Debian's, with matplotlib
JOBS="${JOBS:-$(nproc)}"
# BINARY=path runs a copy of abrods, so that a rebuild during a long sweep cannot change it.
BINARY="${BINARY:-$ABRODS}"
mkdir -p "$DATA" "$FIG"
# STATUS=1 bash bench/experiments/X.sh says how far X's sweeps have come and runs nothing
# (the scripts' thresholds and plots included).
if [ -n "${STATUS:-}" ]; then THETAC=true; PY=true; fi
[ -x "$ABRODS" ] || bash "$ROOT/scripts/build"

# sharded_sweep NAME SHARDS SWEEP-ARGS... -- ABRODS-FLAGS...
# Runs the sweep as SHARDS shards one after the other (with --seeds equal to
# SHARDS, shard k holds seed k+1 of every point, so a whole curve exists after
# the first shard), resumable from $DATA/NAME.d, and merges them into
# $DATA/NAME.csv.
sharded_sweep() {
  local name=$1 shards=$2
  shift 2
  if [ -n "${STATUS:-}" ]; then
    "$SWEEP" --status --workdir "$DATA/$name.d" --out "$DATA/$name.csv" "$@"
    return
  fi
  local parts=()
  for ((k = 0; k < shards; k++)); do
    "$SWEEP" --binary "$BINARY" --jobs "$JOBS" --workdir "$DATA/$name.d" --shard "$k/$shards" \
      --out "$DATA/$name.part$k.csv" "$@"
    parts+=("$DATA/$name.part$k.csv")
  done
  "$SWEEP" --merge "${parts[@]}" --out "$DATA/$name.csv"
  rm -f "${parts[@]}"
}
