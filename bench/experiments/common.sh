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
# SHARDS=A-B runs only shards A to B (seeds A+1 to B+1: a sweep's first seeds in one call, the
# rest in another) and writes NAME.csv from every run the workdir has finished (abrods-sweep --collect).
# speed_dt V: the step for rod speed V (cm/s): the default 0.02 s where the speed bound
# (docs/model.md: dt <= 0.0294 s x 0.34 / V) allows it, else 0.01 s.
speed_dt() { awk -v v="$1" 'BEGIN { print (0.0294 * 0.34 / v >= 0.02) ? 0.02 : 0.01 }'; }
sharded_sweep() {
  local name=$1 shards=$2
  shift 2
  if [ -n "${STATUS:-}" ]; then
    "$SWEEP" --status --workdir "$DATA/$name.d" --out "$DATA/$name.csv" "$@"
    return
  fi
  # A shard whose runs left to make do not fill JOBS cores evenly (one run a shard, or 5 angles
  # on 2 cores: 2 + 2 + 1) would leave cores idle, so shards then run side by side, JOBS at
  # once, each on one core; shards touch disjoint runs. So do shards of fewer than 2 x JOBS
  # runs: with one round or two, a core idles while the round's longest run finishes (120 and
  # 140 deg, the wider trap holding fewer rods), where side by side it idles only while two
  # shards' totals differ, each holding the same angles. The runs left, not the shard's runs: a
  # sweep grown by an angle has one run a shard to make.
  local parts=() per=0 left together=1 jobs k j pid pids first=0 last=$((shards - 1))
  if [ -n "${SHARDS:-}" ]; then
    if ! [[ "$SHARDS" =~ ^([0-9]+)-([0-9]+)$ ]] || [ "${BASH_REMATCH[1]}" -gt "${BASH_REMATCH[2]}" ] ||
       [ "${BASH_REMATCH[2]}" -ge "$shards" ]; then
      echo "SHARDS=$SHARDS: give A-B with 0 <= A <= B < $shards (the sweep $name has $shards shards)" >&2
      exit 2
    fi
    first=${BASH_REMATCH[1]} last=${BASH_REMATCH[2]}
  fi
  for ((j = first; j <= last; j++)); do
    left=$("$SWEEP" --status --workdir "$DATA/$name.d" --shard "$j/$shards" --out /dev/null "$@" |
           sed -n 's/.*: \([0-9]*\) of \([0-9]*\) runs finished.*/\2 \1/p' | awk '{ print $1 - $2 }')
    [ "${left:-0}" -le "$per" ] || per=$left
  done
  if [ "$per" -ge 1 ] && { [ $((per % JOBS)) -ne 0 ] || [ "$per" -lt $((2 * JOBS)) ]; }; then together=$JOBS; fi
  jobs=$((JOBS / together))
  for ((k = first; k <= last; k += together)); do
    pids=()
    for ((j = k; j < k + together && j <= last; j++)); do
      "$SWEEP" --binary "$BINARY" --jobs "$jobs" --workdir "$DATA/$name.d" --shard "$j/$shards" \
        --out "$DATA/$name.part$j.csv" "$@" &
      pids+=($!)
      parts+=("$DATA/$name.part$j.csv")
    done
    for pid in "${pids[@]}"; do wait "$pid"; done
  done
  if [ "$first" -eq 0 ] && [ "$last" -eq $((shards - 1)) ]; then
    "$SWEEP" --merge "${parts[@]}" --out "$DATA/$name.csv"
  else
    "$SWEEP" --collect --workdir "$DATA/$name.d" --out "$DATA/$name.csv" "$@"
  fi
  rm -f "${parts[@]}"
}
