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
mkdir -p "$DATA" "$FIG"
[ -x "$ABRODS" ] || bash "$ROOT/scripts/build"
