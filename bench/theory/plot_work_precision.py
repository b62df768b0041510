#!/usr/bin/python3
"""Plots the work-precision CSV of ode-work-precision: log error against log wall time, one line
per GSL stepper, one panel per problem. Writes FILE.png.tmp, then renames it (never half a PNG).

usage: plot_work_precision.py CSV PNG
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# Errors below double rounding are drawn at this floor so log axes stay finite.
ERR_FLOOR = 1e-16


def load(path):
    rows = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            rows.append(r)
    return rows


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    rows = load(argv[1])
    problems = list(dict.fromkeys(r["problem"] for r in rows))
    steppers = list(dict.fromkeys(r["stepper"] for r in rows))
    fig, axes = plt.subplots(1, len(problems), figsize=(5.2 * len(problems), 4.6), squeeze=False)
    markers = "os^vD<>pPX*h"
    for ax, prob in zip(axes[0], problems):
        for i, st in enumerate(steppers):
            pts = [r for r in rows if r["problem"] == prob and r["stepper"] == st]
            ok = [r for r in pts if r["status"] == "ok"]
            if not ok:
                continue
            t = [float(r["wall_s"]) for r in ok]
            e = [max(float(r["max_rel_err"]), ERR_FLOOR) for r in ok]
            ax.loglog(t, e, marker=markers[i % len(markers)], ms=4, lw=1, label=st)
        ax.set_title(prob)
        ax.set_xlabel("wall time per solve (s)")
        ax.set_ylabel("max relative error")
        ax.grid(True, which="major", alpha=0.3)
    axes[0][0].legend(fontsize=7, ncol=2)
    fig.suptitle("GSL odeiv2 steppers, tolerances 1e-3 to 1e-12 (failed runs omitted)")
    fig.tight_layout()
    tmp = argv[2] + ".tmp"
    fig.savefig(tmp, dpi=110, format="png")
    os.replace(tmp, argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
