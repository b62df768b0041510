#!/usr/bin/env bash
# `cmake --install` puts the tools, and only ours, under a prefix, and the
# installed abrods-sweep runs the abrods installed beside it.
set -euo pipefail
build=$1
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" --component tools >/dev/null
fail=0
for f in abrods thetac-predict abrods-sweep abrods-thetac abrods-report; do
  [ -x "$prefix/bin/$f" ] || { echo "FAIL: bin/$f not installed"; fail=1; }
done
# Box2D is linked in statically: none of its library, headers or CMake files.
if find "$prefix" | grep -qi box2d; then
  echo "FAIL: Box2D files installed:"; find "$prefix" | grep -i box2d; fail=1
fi
cd "$prefix"
# The PATH holds no other abrods: the sweep must find the one beside it.
PATH=/usr/bin:/bin "$prefix/bin/abrods-sweep" --grid trap.theta=60 --seeds 1 --jobs 1 \
  --out s.csv -- --duration 2 --output.average-last 0.5 >/dev/null
# One run, and its eta measured (the 4th column, eta_mean, not empty).
[ "$(awk -F, 'NR == 2 && $2 == 60 && $4 != ""' s.csv | wc -l)" = 1 ] || { echo "FAIL: installed sweep gave:"; cat s.csv; fail=1; }
# The installed tools find the package installed beside them.
PATH=/usr/bin:/bin "$prefix/bin/abrods-report" --help >/dev/null || { echo "FAIL: installed abrods-report"; fail=1; }
# The Python component: the package, its extension and abrods.analysis, importable from the prefix.
cmake --install "$build" --prefix "$prefix" --component python >/dev/null
PYTHONPATH=$(echo "$prefix"/lib/python3*/dist-packages) /usr/bin/python3 -c \
  "import abrods, abrods.analysis.thetac; abrods.Scene(); assert abrods.__file__.startswith('$prefix')" ||
  { echo "FAIL: the installed package does not import"; fail=1; }
exit $fail
