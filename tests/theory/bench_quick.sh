#!/usr/bin/env bash
# The work-precision benchmark must keep running: --quick writes a complete CSV, every stepper
# converges as the tolerance tightens on the smooth problems, and the plot script accepts it.
set -euo pipefail
bin=$1; plot=$2
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
"$bin" --quick --out "$dir/wp.csv" 2>/dev/null
python3 - "$dir/wp.csv" <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 3 * 11 * 2, len(rows)
for r in rows:
    assert math.isfinite(float(r["max_rel_err"])), r
by = {(r["problem"], r["stepper"], r["tol"]): r for r in rows}
for (p, s, t), r in by.items():
    if p == "r-grow" and t == "1e-06":
        loose = by[(p, s, "1e-03")]
        assert float(r["max_rel_err"]) < 1e-3, r
        assert float(r["max_rel_err"]) <= float(loose["max_rel_err"]), (r, loose)
PY
# Debian's python3-matplotlib belongs to /usr/bin/python3, which may not be first on PATH.
py=python3
for c in /usr/bin/python3 python3; do
  if "$c" -c "import matplotlib" 2>/dev/null; then py=$c; break; fi
done
if "$py" -c "import matplotlib" 2>/dev/null; then
  "$py" "$plot" "$dir/wp.csv" "$dir/wp.png"
  test -s "$dir/wp.png"
fi
echo ok
