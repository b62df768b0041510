#!/usr/bin/env bash
# The plot scripts run on CSVs of the agreed formats and write a PNG each.
# The sweep and theta_c inputs are small made-up tables: this checks the
# scripts, not the physics. usage: plots.sh PLOTS_DIR ABRODS WORKDIR
set -euo pipefail
plots="$1"; abrods="$2"; w="$3"
py=/usr/bin/python3
mkdir -p "$w"
"$abrods" --quiet --duration 3 --config /dev/null --trap.theta 90 --species A,B --A.count 60 \
  --B.count 60 --output.timeseries "$w/run.csv" >/dev/null
$py "$plots/plot_eta_t.py" "$w/eta_t.png" "$w/run.csv=test"
$py "$plots/plot_purity.py" "$w/purity.png" "$w/run.csv" A --rest
printf 'theta_deg,seed,eta_mean,eta_std,samples\n90,1,0.8,0.05,10\n90,2,0.7,0.04,10\n130,1,0.05,0.02,10\n130,2,0.02,0.01,10\n' >"$w/sweep.csv"
$py "$plots/plot_eta_theta.py" "$w/eta_theta.png" "$w/sweep.csv"
printf 'param,value,thetac_deg,thetac_lo_deg,thetac_hi_deg\ntau,5,100,95,105\ntau,10,115,110,120\ntau,20,125,120,130\n' >"$w/thetac.csv"
$py "$plots/plot_thetac.py" "$w/thetac.png" "$w/thetac.csv" --alpha 2
# A wrong input names the missing column and fails.
if $py "$plots/plot_eta_theta.py" "$w/bad.png" "$w/thetac.csv" 2>"$w/err.txt"; then exit 1; fi
grep -q "no column theta_deg" "$w/err.txt"
for f in eta_t purity eta_theta thetac; do
  [ "$(head -c 4 "$w/$f.png" | tail -c 3)" = "PNG" ] || { echo "FAIL: $f.png is not a PNG"; exit 1; }
done
echo "4 plots written"
