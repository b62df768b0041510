#!/usr/bin/env python3
"""eta(theta) from a sweep CSV, one row per run:
theta_deg,seed,eta_mean,eta_std,...   (further columns are ignored)
Points: mean of eta_mean over the seeds at each angle; error bars: standard
error over the seeds (with one seed, that run's own eta_std).

usage: plot_eta_theta.py OUT.png SWEEP.csv
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import abrods_csv

if len(sys.argv) != 3:
    raise SystemExit(__doc__)
c = abrods_csv.read(sys.argv[2])
abrods_csv.require(c, ["theta_deg", "seed", "eta_mean", "eta_std"], sys.argv[2])
thetas = np.unique(c["theta_deg"])
mean, err, n = [], [], []
for t in thetas:
    m = c["theta_deg"] == t
    e = c["eta_mean"][m]
    mean.append(e.mean())
    err.append(e.std(ddof=1) / np.sqrt(len(e)) if len(e) > 1 else c["eta_std"][m][0])
    n.append(len(e))
fig, ax = plt.subplots(figsize=(6, 3.6))
ax.errorbar(thetas, mean, yerr=err, fmt="o-", capsize=3)
ax.set_xlabel(r"trap opening angle $\theta$ (degrees)")
ax.set_ylabel(r"$\eta$")
ax.set_title(f"{len(c['seed'])} runs, {min(n)}-{max(n)} seeds per angle", fontsize=9)
ax.set_ylim(bottom=0)
fig.tight_layout()
fig.savefig(sys.argv[1], dpi=120)
