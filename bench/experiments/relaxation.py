#!/usr/bin/python3
"""How far each point's runs are from their stationary state. Per parameter
point of an abrods-sweep --timeseries workdir (seeds pooled), the mean series
of eta over the runs, fitted from --from (default: a third of the shortest
run) to the shortest run's end by a single exponential approach

    eta(t) = eta_inf - b exp(-t / T),

with errors from a bootstrap over the seeds (runs drawn with replacement,
--bootstrap times, each draw's mean refitted; standard errors scaled by
sqrt(n / (n - 1)), T's as its 16-84 % range), so that the error bars are
those of independent runs, not of correlated samples. Runs sampled on other
grids are interpolated onto the first run's; runs longer than the shortest
are read to its end (said on stderr).

The single exponential is an assumption, not a law: a trap filled by rods
diffusing in from a finite box approaches its plug exponentially once the
plug has nucleated (the free rods are used up at a rate proportional to their
number), but nucleation and the plug's own rearrangements are not
exponential. So the fit says how long the relaxation is (T, and the run's
length in units of T) and how far the last third still is from where the
curve is heading (gap = eta_inf - last third), not what eta is at t = inf.
Verdicts, in this order:
  undecided (n runs)   fewer than 3 runs;
  flat                 the fitted change over the window is below twice its
                       bootstrap error, or below --noise-floor;
  no plateau in sight  the fit's T is at the grid's top (100 spans: a line),
                       or half the draws' are;
  T unresolved         half T's 68 % range exceeds T / 2, or more than 10 %
                       of the draws' fits end at a grid edge;
  relaxed              |gap| + 2 SE(gap) is below the last third's own error
                       bar: running on would not move the result;
  still relaxing       otherwise.

  bench/experiments/relaxation.py docs/data/sweeps/kick_friction_strong_19l.d \\
      --only epsilon=0.7 [--out docs/data/sweeps/kick_strong_relaxation.csv]
"""
import argparse
import glob
import math
import os
import random
import sys


sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.cli import only_values  # noqa: E402
from abrods.analysis.runs import point_kept, point_of, series_of, value_order as order  # noqa: E402
from abrods.analysis.relaxation import analyse, approach, point_series  # noqa: E402
from abrods.analysis.tables import write_rows  # noqa: E402


# Columns a row adds to its point's parameters.
RESULT_COLUMNS = ("workdir", "runs", "end_s", "eta_last_third", "eta_last_third_se", "change",
                  "change_se", "eta_inf", "eta_inf_se", "T_s", "T_lo_s", "T_hi_s", "T_edge",
                  "end_over_T", "gap", "gap_se", "verdict")


def read_series(path, column):
    try:
        return series_of(path, column)
    except KeyError:
        sys.exit(f"relaxation: {path}: no column '{column}' (--column)")


def plot(path, curves, column):
    """Each point's whole mean series (from t = 0, to the shortest run's end),
    with the fitted approach over its fit window where there is one."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for label, paths, t0, row, fitted in curves:
        t, table, _, _ = point_series(paths, column, 0.0)
        m = table.mean(axis=0)
        se = table.std(axis=0, ddof=1) / math.sqrt(len(paths)) if len(paths) > 1 else 0 * m
        line, = ax.plot(t, m, lw=1, label=f"{label} ({row['verdict']})")
        ax.fill_between(t, m - se, m + se, color=line.get_color(), alpha=0.2, lw=0)
        if fitted is not None:
            s = t[t >= t0] - t0
            ax.plot(s + t0, approach(s, *fitted), ls="--", color=line.get_color(), lw=1)
    ax.set_xlabel("t (s)")
    ax.set_ylabel(column)
    ax.legend(fontsize=7)
    fig.tight_layout()
    from abrods.analysis.figures import save_figure
    save_figure(fig, path, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("workdir", nargs="+")
    ap.add_argument("--only", action="append", default=[], metavar="KEY=V1,V2",
                    help="only points with these values (repeatable)")
    ap.add_argument("--column", default="eta[1]")
    ap.add_argument("--from", dest="t_from", type=float,
                    help="fit from this time (s) [a third of the shortest run]")
    ap.add_argument("--bootstrap", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1, help="the bootstrap's seed")
    ap.add_argument("--noise-floor", type=float, default=0.01,
                    help="a total change of eta below this is no trend [0.01]")
    ap.add_argument("--out", help="CSV to write")
    ap.add_argument("--plot", metavar="PNG",
                    help="each point's mean eta(t) over its runs (band: SE over runs) and its fit")
    a = ap.parse_args()
    only = only_values(a.only, "relaxation")
    rows, curves = [], []
    for d in a.workdir:
        name = os.path.basename(os.path.normpath(d))
        points = {}
        for path in sorted(glob.glob(os.path.join(d, "*.ts.csv.gz"))):
            # A run being extended keeps its old NAME.csv until it ends, and its
            # series is replaced atomically then: either is a finished run.
            if not os.path.exists(path[:-len(".ts.csv.gz")] + ".csv"):
                continue  # under way for the first time: no series yet worth reading
            p = point_of(path)
            if not point_kept(p, only):
                continue
            if not read_series(path, a.column):
                print(f"relaxation: {path}: no samples, left out", file=sys.stderr)
                continue
            points.setdefault(tuple(p.items()), []).append(path)
        if not points:
            print(f"relaxation: {d}: no finished runs with time series", file=sys.stderr)
            continue
        for key in sorted(points, key=lambda k: [order(v) for _, v in k]):
            paths = points[key]
            row = {"workdir": name}
            row.update(dict(key))
            end = min(read_series(p, a.column)[-1][0] for p in paths)
            t_from = a.t_from if a.t_from is not None else end / 3
            label = ", ".join(f"{k}={v}" for k, v in key)
            if t_from >= 2 * end / 3:
                sys.exit(f"relaxation: --from {t_from:g} s: must be before the last third "
                         f"of the shortest run ({2 * end / 3:g} s at {label})")
            t, table, end, cut = point_series(paths, a.column, t_from)
            if cut:
                print(f"relaxation: {name} {label}: {cut} of {len(paths)} runs read only to "
                      f"{end:g} s, the shortest run's end", file=sys.stderr)
            if len(t) < 10:
                row.update({"runs": len(paths), "end_s": f"{end:g}", "verdict": "too few samples"})
            else:
                # Each point's own draws, so that its errors do not depend on
                # which other points were read before it.
                rng = random.Random(f"{a.seed}:{name}:{label}")
                result, fitted = analyse(t, table, end, a.bootstrap, rng, a.noise_floor)
                row.update(result)
                if a.plot:
                    curves.append((f"{name} {label}", paths, t[0], row, fitted))
            rows.append(row)
    if not rows:
        print("relaxation: no runs", file=sys.stderr)
        return 2
    if a.out:
        write_rows(a.out, rows)
    if a.plot:
        plot(a.plot, curves, a.column)
    print("| workdir | point | runs | end (s) | last third (± SE) | change over the fit (± SE) | "
          "eta_inf (± SE) | T (s, 68 %) | end / T | gap (± SE) | verdict |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        point = ", ".join(f"{k}={v}" for k, v in r.items() if k not in RESULT_COLUMNS)

        def pm(k, digits=3):
            if k not in r:
                return "-"
            se = f" ± {float(r[k + '_se']):.{digits}f}" if r.get(k + "_se") else ""
            return f"{float(r[k]):.{digits}f}{se}"

        T = "-"
        if "T_s" in r:
            T = (f"< {float(r['T_hi_s']):.0f}" if r["T_edge"] == "low" else
                 f"{float(r['T_s']):.0f} [{float(r['T_lo_s']):.0f}, {float(r['T_hi_s']):.0f}]")
        print(f"| {r['workdir']} | {point} | {r['runs']} | {r['end_s']} | {pm('eta_last_third')} | "
              f"{pm('change')} | {pm('eta_inf')} | {T} | {r.get('end_over_T', '-')} | "
              f"{pm('gap')} | {r['verdict']} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
