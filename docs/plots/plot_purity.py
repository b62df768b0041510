#!/usr/bin/env python3
"""Sorting purity(t): the share of species KEEP among the rods in the trap
(n_trap_* columns; with --rest, among the rods at rest there, n_rest_*).

usage: plot_purity.py OUT.png RUN.csv KEEP [--rest]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import abrods_csv

if len(sys.argv) < 4:
    raise SystemExit(__doc__)
out, path, keep = sys.argv[1:4]
prefix = "n_rest_" if "--rest" in sys.argv[4:] else "n_trap_"
c = abrods_csv.read(path)
species = [n[len(prefix):] for n in c if n.startswith(prefix)]
if keep not in species:
    raise SystemExit(f"{path}: no column {prefix}{keep} (species: {', '.join(species)})")
total = sum(c[prefix + s] for s in species)
with np.errstate(invalid="ignore", divide="ignore"):
    purity = np.where(total > 0, c[prefix + keep] / total, np.nan)
fig, ax1 = plt.subplots(figsize=(6, 3.6))
ax1.plot(c["time"], purity, color="C0", label=f"purity ({keep} share)")
ax1.set_ylim(0, 1.05)
ax1.set_xlabel("t (s)")
ax1.set_ylabel(f"share of {keep} in the trap")
ax2 = ax1.twinx()
for k, s in enumerate(species):
    ax2.plot(c["time"], c[prefix + s], color=f"C{k + 1}", lw=0.8, label=f"{prefix}{s}")
ax2.set_ylabel("rods")
lines = ax1.get_legend_handles_labels()
more = ax2.get_legend_handles_labels()
ax1.legend(lines[0] + more[0], lines[1] + more[1], loc="center right")
fig.tight_layout()
fig.savefig(out, dpi=120)
