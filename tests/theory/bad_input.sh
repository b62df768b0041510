#!/usr/bin/env bash
# Each bad input must exit 2 with exactly one stderr line naming the flag and the valid range.
set -uo pipefail
bin=$1
fail=0
check() {  # check FLAG-NAME ARGS...
  local name=$1; shift
  local err rc
  err=$("$bin" "$@" 2>&1 >/dev/null); rc=$?
  local lines; lines=$(printf '%s\n' "$err" | grep -c .)
  if [ "$rc" -ne 2 ] || [ "$lines" -ne 1 ] || ! grep -q -- "--$name" <<<"$err" ||
     ! grep -q "valid" <<<"$err"; then
    echo "FAIL: $* -> rc=$rc stderr='$err'"; fail=1
  fi
}
check phi --phi -0.1
check v --v -1
check tau --tau -0.16
check deff --deff -1e-3
check deff --deff 0
check alpha --alpha -1
check theta ode --theta 0
check theta ode --theta -10
check theta ode --theta 181
check theta ode --theta 200
check phi --phi abc
check v --v 1e3x
check tau --tau ""
check deff --deff nan
check v --v inf
check r0 ode --theta 50 --r0 -1
check points ode --theta 50 --points 2.5
check stepper ode --theta 50 --stepper euler
check format --format xml
check supply trap --theta 50 --supply -1
check supply trap --theta 50 --supply 0.05
check r0 trap --theta 50 --r0 100
check B energy --theta 50 --B -1
check K energy --theta 50 --K 0
check level fit --csv a.csv --level 1
check level fit --csv a.csv --level 0
check csv fit --csv /nonexistent/file.csv
check csv fit
check csv fit --csv "a.csv,,b.csv"
check csv fit --csv "a.csv,"
check theta energy --theta 1e400
# Finite ranges for every scale, so that no result is inf or NaN.
check t-end ode --theta 100 --t-end 1e308
check alpha --alpha 1e300
check v --v 1e300
check tau --tau 1e-308
check deff --deff 1e-300
check G energy --theta 50 --G 1e300
# Decimal numbers only: no hex, no blanks.
check v --v 0x1p-2
check tau --tau 0x14
check v --v " 0.3"
check v --v "0.3 "
# A threshold table's bad rows are named, with their line.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
hdr="param,value,thetac_deg,thetac_lo_deg,thetac_hi_deg"
fit_check() {  # fit_check WHAT-IT-MUST-SAY CSV-BODY
  local say=$1 body=$2 err rc
  printf '%s\n%s\n' "$hdr" "$body" >"$tmp/t.csv"
  err=$("$bin" fit --csv "$tmp/t.csv" 2>&1 >/dev/null); rc=$?
  if [ "$rc" -ne 2 ] || [ "$(printf '%s\n' "$err" | grep -c .)" -ne 1 ] ||
     ! grep -q -- "--csv" <<<"$err" || ! grep -qF -- "$say" <<<"$err"; then
    echo "FAIL: fit of '$body' -> rc=$rc stderr='$err'"; fail=1
  fi
}
fit_check "line 3: thetac_lo_deg 120 is not below thetac_hi_deg 110" $'tau,1,100,95,105\ntau,2,115,120,110\ntau,4,125,120,130'
fit_check "line 2: thetac_lo_deg 100 is not below thetac_hi_deg 100" $'tau,1,100,100,100\ntau,2,115,110,120'
fit_check "line 3: 3 fields, but the header has 5" $'tau,1,100,95,105\ntau,2,115\ntau,4,125,120,130,9'
fit_check "line 2: thetac_deg 'abc' is not a number" $'tau,1,abc,95,105\ntau,2,115,110,120'
fit_check "line 3: value 'x' is not a number" $'tau,1,100,95,105\ntau,x,115,110,120'
# Valid edge values are accepted.
"$bin" ode --theta 180 >/dev/null || { echo "FAIL: --theta 180 rejected"; fail=1; }
"$bin" --arm inf >/dev/null || { echo "FAIL: --arm inf rejected"; fail=1; }
"$bin" ode --theta 100 --t-end 1e12 >/dev/null || { echo "FAIL: --t-end 1e12 rejected"; fail=1; }
[ $fail -eq 0 ] && echo ok
exit $fail
