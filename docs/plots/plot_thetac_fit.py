#!/usr/bin/python3
"""theta_c against tau with the theory's fitted curve.

Runs `thetac-predict fit` on a theta_c table (param = tau) and draws the
measured theta_c with their bootstrap intervals, the fitted
theta_c = (phi v^2 tau / D_eff)^(1/(1+alpha)) with the fitted D_eff and alpha,
and the taus where no threshold was seen (trapping absent in the swept range).

usage: plot_thetac_fit.py OUT.png THETAC.csv [thetac-predict fit flags...]
"""
import json
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import abrods_csv

if len(sys.argv) < 3:
    raise SystemExit(__doc__)
out, table = sys.argv[1:3]
flags = sys.argv[3:]
root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
predict = os.path.join(root, "build", "theory", "thetac-predict")
p = subprocess.run([predict, "fit", "--csv", table, "--format", "json"] + flags,
                   capture_output=True, text=True)
if p.returncode != 0:
    raise SystemExit(p.stderr.strip())
fit = json.loads(p.stdout)
phi = v = None
for k, val in zip(flags[::2], flags[1::2]):
    if k == "--phi":
        phi = float(val)
    if k == "--v":
        v = float(val)
phi = 0.1 if phi is None else phi
v = 0.34 if v is None else v
c = abrods_csv.read(table)
fig, ax = plt.subplots(figsize=(6, 3.8))
meas = [r for r in zip(c["value"], c["thetac_deg"], c["thetac_lo_deg"], c["thetac_hi_deg"])]
have = [r for r in meas if str(r[1]) not in ("", "nan") and not (isinstance(r[1], float) and math.isnan(r[1]))]
none = [r[0] for r in meas if r not in have]
if have:
    x = np.array([float(r[0]) for r in have])
    y = np.array([float(r[1]) for r in have])
    lo = np.array([float(r[2]) for r in have])
    hi = np.array([float(r[3]) for r in have])
    ax.errorbar(x, y, yerr=[y - lo, hi - y], fmt="o", color="C0", capsize=3,
                label="abrods (halfway crossing, 95 % bootstrap)")
    xs = np.geomspace(min(x.min(), *(float(n) for n in none)) if none else x.min(), x.max() * 1.5, 200)
    curve = np.degrees((phi * v * v * xs / fit["deff"]) ** (1.0 / (1.0 + fit["alpha"])))
    err = lambda k: f" ± {fit[k]:.2g}" if isinstance(fit.get(k), (int, float)) and fit[k] > 0 else ""
    ax.plot(xs, curve, color="C1",
            label=f"theory fit: D_eff = {fit['deff']:.3g}{err('deff_err')} cm²/s, "
                  f"α = {fit['alpha']:.2f}{err('alpha_err') or ' (fixed)'}")
for n in none:
    ax.axvline(float(n), color="0.6", ls=":", lw=1)
if none:
    ax.plot([], [], color="0.6", ls=":", label="no threshold in 20–140°")
ax.set_xscale("log")
ax.set_xlabel("persistence time τ (s)")
ax.set_ylabel("θ_c (deg)")
ax.legend(fontsize=7, loc="lower right")
fig.tight_layout()
tmp = out + ".tmp.png"
fig.savefig(tmp, dpi=130)
os.replace(tmp, out)
