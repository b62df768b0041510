#!/usr/bin/env bash
# With no flags thetac-predict must print the paper's estimates (Kumar et al. 2019, Sec. V).
set -euo pipefail
out=$("$1")
grep -q "alpha = 2: theta_c = 1.228 rad (70.3 deg)" <<<"$out" || { echo "alpha=2 line missing:"; echo "$out"; exit 1; }
grep -q "alpha = 3: theta_c = 1.166 rad (66.8 deg)" <<<"$out" || { echo "alpha=3 line missing:"; echo "$out"; exit 1; }
# Machine formats parse and never contain NaN or inf.
"$1" --format json | python3 -c 'import json,sys; d=json.load(sys.stdin); assert len(d["rows"])==2'
for f in csv json text; do
  for sub in "" "ode --theta 100" "ode --theta 40 --r0 0"; do
    if "$1" $sub --format $f | grep -qiE "nan|inf([^o]|$)"; then echo "non-finite in: $sub --format $f"; exit 1; fi
  done
done
echo ok
