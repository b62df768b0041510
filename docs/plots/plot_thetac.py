#!/usr/bin/env python3
"""theta_c against a parameter with the theory's curve, from
param,value,thetac_deg,thetac_lo_deg,thetac_hi_deg   (one parameter per file).

The theory gives theta_c = (phi v^2 tau / D_eff)^(1/(1+alpha)) up to unknown
order-one prefactors (docs/theory.md), so the curve's exponent is the
theory's and its amplitude is fitted (least squares in log theta_c); the
legend says so. Parameters: tau, v, phi (or fill), D (D_eff or D_r).

usage: plot_thetac.py OUT.png THETAC.csv [--alpha 2|3]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import abrods_csv

args = sys.argv[1:]
alpha = 2.0
if "--alpha" in args:
    i = args.index("--alpha")
    alpha = float(args[i + 1])
    del args[i:i + 2]
if len(args) != 2:
    raise SystemExit(__doc__)
out, path = args
c = abrods_csv.read(path)
abrods_csv.require(c, ["param", "value", "thetac_deg", "thetac_lo_deg", "thetac_hi_deg"], path)
params = set(c["param"])
if len(params) != 1:
    raise SystemExit(f"{path}: one parameter per file, found {', '.join(sorted(params))}")
param = params.pop()
powers = {"tau": 1, "v": 2, "phi": 1, "fill": 1, "D": -1, "D_eff": -1, "D_r": -1}
if param not in powers:
    raise SystemExit(f"{path}: param '{param}' has no theory exponent; use one of {', '.join(powers)}")
p = powers[param] / (1 + alpha)
x, y = c["value"], c["thetac_deg"]
ok = np.isfinite(y) & (y > 0) & (x > 0)
amp = np.exp(np.mean(np.log(y[ok]) - p * np.log(x[ok])))
fig, ax = plt.subplots(figsize=(6, 3.6))
ax.errorbar(x, y, yerr=[y - c["thetac_lo_deg"], c["thetac_hi_deg"] - y], fmt="o", capsize=3,
            label="abrods")
xs = np.geomspace(x[ok].min(), x[ok].max(), 100)
ax.plot(xs, amp * xs ** p, "--",
        label=rf"theory $\propto$ {param}$^{{{powers[param]}/(1+\alpha)}}$, $\alpha$={alpha:g}, amplitude fitted")
ax.set_xscale("log")
ax.set_xlabel(param)
ax.set_ylabel(r"$\theta_c$ (degrees)")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(out, dpi=120)
