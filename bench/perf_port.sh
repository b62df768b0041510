#!/usr/bin/env bash
# perf profiles behind the missed port targets (docs/performance.md): self
# time by symbol, call graphs recorded (-g). Writes docs/data/bench/perf_*.txt
# and perf.commands. Usage: bench/perf_port.sh [BUILD_DIR [NAME..]] (default
# /tmp/v3/build, every profile; with names only those, appended to perf.commands).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
b=${1:-/tmp/v3/build}
shift || true
only=" $* "
out=$root/docs/data/bench
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
[ "$only" = "  " ] && : > "$out/perf.commands"
prof() {  # name, command...
  local name=$1; shift
  [ "$only" = "  " ] || [[ "$only" == *" $name "* ]] || return 0
  echo "# $name: 1-min load before $(cut -d' ' -f1 /proc/loadavg)" >> "$out/perf.commands"
  echo "perf record -g -F 499 -o perf.data $* > /dev/null" >> "$out/perf.commands"
  echo "perf report -i perf.data --no-children --sort sym --stdio | grep -v '^#' | grep '%' | head -40 > docs/data/bench/perf_$name.txt" >> "$out/perf.commands"
  perf record -q -g -F 499 -o "$tmp/perf.data" "$@" > "$tmp/out.csv" 2>/dev/null
  { echo "# $* (1-min load at the end: $(cut -d" " -f1 /proc/loadavg))"; cat "$tmp/out.csv"
    perf report -i "$tmp/perf.data" --no-children --sort sym --stdio 2>/dev/null | grep -v '^#' | grep -E '^ +[0-9.]+%' | head -40; } \
    > "$out/perf_$name.txt"
}
prof trap "$b/bench/bench-step" --threads 1 --bench.header 1 --bench.warmup 120 --bench.measure 10
prof walls_periodic "$b/bench/bench-step" -c "$root/bench/scenes/bulk.ini" --count 1000 --box.side 9.6 \
  --box.type periodic --threads 1 --bench.header 1 --bench.warmup 10 --bench.measure 20
prof walls_square "$b/bench/bench-step" -c "$root/bench/scenes/bulk.ini" --count 1000 --box.side 9.6 \
  --box.type square --threads 1 --bench.header 1 --bench.warmup 10 --bench.measure 20
prof bulk_1e5 "$b/bench/bench-step" -c "$root/bench/scenes/bulk.ini" --count 100000 --box.side 180.6239 \
  --box.type periodic --threads 1 --bench.header 1 --bench.warmup 1 --bench.measure 0.1
prof bulk_1e3 "$b/bench/bench-step" -c "$root/bench/scenes/bulk.ini" --count 1000 --box.side 18.0624 \
  --box.type periodic --threads 1 --bench.header 1 --bench.warmup 1 --bench.measure 20
prof threads2 "$b/bench/bench-step" -c "$root/bench/scenes/bulk.ini" --count 10000 --box.side 28.5591 \
  --box.type periodic --threads 2 --bench.header 1 --bench.warmup 1 --bench.measure 1
prof threads1 "$b/bench/bench-step" -c "$root/bench/scenes/bulk.ini" --count 10000 --box.side 28.5591 \
  --box.type periodic --threads 1 --bench.header 1 --bench.warmup 1 --bench.measure 1
sed -i "s|$root/||g; s|$b/|/tmp/v3/build/|g" "$out/perf.commands" "$out"/perf_*.txt
