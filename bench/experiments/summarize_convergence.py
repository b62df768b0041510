#!/usr/bin/python3
"""Experiment (h): eta over the last third of each run (the summary's
eta_mean; the sweep's --output.average-last is 1/3), per accuracy setting and
angle, mean and standard error over seeds, and whether each finer setting
agrees with the default within its errors (|difference| < 2 combined SE).
The settings are the workdirs conv_NAME.d that exist (default first): (h)'s
substeps48 and dt001, (h2)'s inertial.

  bench/experiments/summarize_convergence.py [docs/data/sweeps]
"""
import csv
import glob
import math
import os
import sys
from collections import defaultdict

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.runs import run_summaries  # noqa: E402
from abrods.analysis.stats import mean_se as stat  # noqa: E402


ORDER = ["default", "substeps48", "dt001", "inertial"]


def main():
    data = sys.argv[1] if len(sys.argv) > 1 else os.path.join("docs", "data", "sweeps")
    found = [os.path.basename(d)[len("conv_"):-len(".d")]
             for d in glob.glob(os.path.join(data, "conv_*.d"))]
    settings = [s for s in ORDER if s in found] + sorted(s for s in found if s not in ORDER)
    eta = defaultdict(lambda: defaultdict(list))  # setting -> theta -> [eta per seed]
    for s in settings:
        for path in run_summaries(os.path.join(data, f"conv_{s}.d")):
            with open(path) as f:
                row = next(csv.DictReader(f))
            eta[s][float(row["trap.theta"])].append(float(row["eta_mean"]))
    thetas = sorted({t for s in eta for t in eta[s]})
    if not thetas:
        print(f"summarize_convergence: no runs under {data}/conv_*.d", file=sys.stderr)
        return 2

    print("| θ | " + " | ".join(f"{s}: η (seeds)" for s in settings) + " | agree with default |")
    print("| --- |" + " --- |" * (len(settings) + 1))
    for t in thetas:
        cells, agree = [], []
        base = stat(eta["default"][t]) if eta["default"][t] else None
        for s in settings:
            xs = eta[s][t]
            if not xs:
                cells.append("–")
                continue
            m, se = stat(xs)
            cells.append(f"{m:.3f} ± {se:.3f} ({len(xs)})" if len(xs) > 1 else f"{m:.3f} (1)")
            if s != "default" and base and len(xs) > 1 and len(eta["default"][t]) > 1:
                z = abs(m - base[0]) / math.hypot(se, base[1]) if math.hypot(se, base[1]) > 0 else 0.0
                agree.append(f"{s} {'yes' if z < 2 else 'no'} (z {z:.1f})")
        print(f"| {t:g}° | " + " | ".join(cells) + " | " + ("; ".join(agree) or "too few seeds") + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
