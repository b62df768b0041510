#!/usr/bin/env python3
"""eta(t) from one or more abrods time-series CSVs (output.timeseries).

usage: plot_eta_t.py OUT.png RUN.csv[=label] [RUN.csv[=label] ...]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import abrods_csv

if len(sys.argv) < 3:
    raise SystemExit(__doc__)
fig, ax = plt.subplots(figsize=(6, 3.6))
for arg in sys.argv[2:]:
    path, _, label = arg.partition("=")
    c = abrods_csv.read(path)
    abrods_csv.require(c, ["time", "eta"], path)
    ax.plot(c["time"], c["eta"], label=label or path)
ax.set_xlabel("t (s)")
ax.set_ylabel(r"trapping efficiency $\eta = N_0 a / A_t$")
ax.set_ylim(bottom=0)
ax.legend()
fig.tight_layout()
fig.savefig(sys.argv[1], dpi=120)
