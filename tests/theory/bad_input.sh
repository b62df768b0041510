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
# Valid edge values are accepted.
"$bin" ode --theta 180 >/dev/null || { echo "FAIL: --theta 180 rejected"; fail=1; }
"$bin" --arm inf >/dev/null || { echo "FAIL: --arm inf rejected"; fail=1; }
[ $fail -eq 0 ] && echo ok
exit $fail
