#!/usr/bin/python3
"""Per parameter point of one or more abrods-sweep workdirs: the mean and
standard error over seeds of chosen summary columns (each run's NAME.csv in
the workdir), as a markdown table, and optionally a figure of the first
column against trap.theta, one curve per workdir and per value of the other
swept keys, with standard-error bars.

  bench/experiments/summarize_points.py docs/data/sweeps/conv_default.d \\
      docs/data/sweeps/outline_bullet_19l.d --columns eta_mean,trap_smectic_mean,trap_tilt_mean,rods \\
      [--plot docs/figures/outline_eta_theta.png] [--label conv_default.d=taper ...] [--only epsilon=0.7]

A point's parameters are the run file's name less its seed (as
stationarity.py reads them). Runs of one workdir are assumed to come from one
build: runs naming two builds (binary_sha256) are refused, and runs that
name none beside runs that name one are counted on stderr. --only KEY=V1,V2
keeps the runs whose KEY is one of the values, in the workdirs whose runs
name KEY (the others are kept whole).
"""
import argparse
import csv
import os
import sys
from collections import defaultdict

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.cli import only_values, workdir_labels  # noqa: E402
from abrods.analysis.runs import params_of, point_kept, run_summaries  # noqa: E402
from abrods.analysis.stats import mean_se as stat  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("workdir", nargs="+")
    ap.add_argument("--columns", default="eta_mean", help="comma-separated summary columns [eta_mean]")
    ap.add_argument("--plot", help="PNG: the first column against trap.theta")
    ap.add_argument("--label", action="append", default=[], help="WORKDIR=LABEL for the table and plot")
    ap.add_argument("--only", action="append", default=[], metavar="KEY=V1,V2",
                    help="only points with these values (repeatable)")
    a = ap.parse_args()
    only = only_values(a.only, "summarize_points")
    cols = [c for c in a.columns.split(",") if c]
    labels = workdir_labels(a.label, "summarize_points")
    data = defaultdict(lambda: defaultdict(list))  # (workdir, other params) -> theta -> [row]
    for d in a.workdir:
        name = os.path.basename(os.path.normpath(d))
        files = run_summaries(d)
        # --only filters a workdir by the keys its runs name: the outlines' sweeps, which sweep no
        # epsilon, sit beside the taper's runs at one epsilon of a sweep over several.
        named = {k: vs for k, vs in only.items() if any(k in params_of(f) for f in files)}
        files = [f for f in files if point_kept(params_of(f), named)]
        if not files:
            print(f"summarize_points: {d}: no finished runs" + (" with " + " ".join(a.only) if only else ""),
                  file=sys.stderr)
            continue
        builds, unnamed = set(), 0
        for path in files:
            with open(path) as f:
                row = next(csv.DictReader(f))
            for c in cols:
                if c not in row:
                    sys.exit(f"summarize_points: {path}: no column '{c}' (has {', '.join(row)})")
            if row.get("binary_sha256"):
                builds.add(row["binary_sha256"])
            else:
                unnamed += 1
            p = params_of(path)
            p.pop("seed", None)
            theta = float(p.pop("trap.theta", "nan"))
            key = (labels.get(name, name), tuple(sorted(p.items())))
            data[key][theta].append(row)
        if len(builds) > 1:
            sys.exit(f"summarize_points: {d}: runs from {len(builds)} builds ({', '.join(sorted(builds))})")
        if builds and unnamed:
            # Runs made before abrods-sweep recorded builds: not checkable, said.
            print(f"summarize_points: {d}: {unnamed} runs name no build (made before binary_sha256), "
                  f"{len(files) - unnamed} name {next(iter(builds))}", file=sys.stderr)
    if not data:
        return 2
    print("| workdir | point | θ | seeds | " + " | ".join(cols) + " |")
    print("| --- | --- | --- | --- |" + " --- |" * len(cols))
    for (wd, other), by_theta in sorted(data.items()):
        point = ", ".join(f"{k}={v}" for k, v in other) or "-"
        for theta in sorted(by_theta):
            rows = by_theta[theta]
            cells = []
            for c in cols:
                # An observable a run could not measure (the tilt of an empty
                # trap) is an empty cell: left out, and the runs that had it said.
                xs = [float(r[c]) for r in rows if r[c] != ""]
                if not xs:
                    cells.append("-")
                    continue
                m, se = stat(xs)
                cells.append(f"{m:.3g}" + (f" ± {se:.2g}" if se == se else "")
                             + (f" ({len(xs)} runs)" if len(xs) < len(rows) else ""))
            print(f"| {wd} | {point} | {theta:g}° | {len(rows)} | " + " | ".join(cells) + " |")
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4))
        for (wd, other), by_theta in sorted(data.items()):
            th = sorted(by_theta)
            th = [t for t in th if any(r[cols[0]] != "" for r in by_theta[t])]
            ms = [stat([float(r[cols[0]]) for r in by_theta[t] if r[cols[0]] != ""]) for t in th]
            lab = wd + ("" if not other else " " + ", ".join(f"{k}={v}" for k, v in other))
            ax.errorbar(th, [m for m, _ in ms], yerr=[0 if s != s else s for _, s in ms],
                        marker="o", capsize=3, label=lab)
        ax.set_xlabel("trap opening θ (deg)")
        ax.set_ylabel(cols[0])
        ax.legend(fontsize=7)
        fig.tight_layout()
        from abrods.analysis.figures import save_figure
        save_figure(fig, a.plot, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
