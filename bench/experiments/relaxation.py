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

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.cli import only_values  # noqa: E402
from abrods.analysis.runs import point_kept, point_of, series_of, value_order as order  # noqa: E402
from abrods.analysis.stats import mean_se as stat  # noqa: E402
from abrods.analysis.tables import write_rows  # noqa: E402



# A relaxation time is resolved when half the bootstrap's 68 % interval of
# it is below this fraction of it, and at most this share of the resamples'
# fits end at the grid's edge.
T_RESOLVED = 0.5
EDGE_SHARE = 0.1
MIN_RUNS = 3  # fewer seeds give a bootstrap of a handful of distinct draws
# Columns a row adds to its point's parameters.
RESULT_COLUMNS = ("workdir", "runs", "end_s", "eta_last_third", "eta_last_third_se", "change",
                  "change_se", "eta_inf", "eta_inf_se", "T_s", "T_lo_s", "T_hi_s", "T_edge",
                  "end_over_T", "gap", "gap_se", "verdict")


def approach(s, eta_inf, b, T):
    """s is the time since the fit window's start, b the amplitude there."""
    return eta_inf - b * np.exp(-s / T)


def linear_part(s, y, T):
    """For a fixed T the model is linear in (eta_inf, b): their least-squares
    values and the residual sum of squares."""
    A = np.column_stack([np.ones_like(s), -np.exp(-s / T)])
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    r = y - A @ coef
    return float(coef[0]), float(coef[1]), float(r @ r)


def fit(s, y):
    """(eta_inf, b, T, edge) of the exponential approach by least squares over
    s = t - t0 (so that b is the amplitude at the window's start and a late
    window stays well conditioned), T found by minimising the residual over a
    log grid from span / 100 to 100 span and refined by golden section (the
    other two are linear given T). edge is "high" when T is at the grid's top
    (the curve is a line: no plateau in sight), "low" at its bottom (a step:
    T is below span / 100), else None."""
    span = s[-1] - s[0]
    logs = np.linspace(math.log(span / 100), math.log(100 * span), 241)
    rss = [linear_part(s, y, math.exp(g))[2] for g in logs]
    k = int(np.argmin(rss))
    edge = "low" if k == 0 else "high" if k == len(logs) - 1 else None
    lo, hi = logs[max(k - 1, 0)], logs[min(k + 1, len(logs) - 1)]
    golden = (math.sqrt(5) - 1) / 2
    for _ in range(40):
        a, b = hi - golden * (hi - lo), lo + golden * (hi - lo)
        if linear_part(s, y, math.exp(a))[2] < linear_part(s, y, math.exp(b))[2]:
            hi = b
        else:
            lo = a
    T = math.exp((lo + hi) / 2)
    eta_inf, amp, _ = linear_part(s, y, T)
    return eta_inf, amp, T, edge


def read_series(path, column):
    try:
        return series_of(path, column)
    except KeyError:
        sys.exit(f"relaxation: {path}: no column '{column}' (--column)")


def point_series(paths, column, t_from):
    """The runs' samples from t_from to the shortest run's end, on the first
    run's time grid (a run sampled on another grid is interpolated onto it),
    and the number of runs cut short."""
    runs = [read_series(p, column) for p in paths]
    end = min(r[-1][0] for r in runs)
    grid = np.array([t for t, _ in runs[0] if t_from <= t <= end])
    table = []
    for r in runs:
        t, x = np.array([u for u, _ in r]), np.array([v for _, v in r])
        table.append(np.interp(grid, t, x))
    cut = sum(r[-1][0] > end for r in runs)
    return grid, np.array(table), end, cut


def readings(s, table, last_mask):
    """One fit of the runs' mean, and what it says: eta_inf, T, the fitted
    change over the window, the gap from the last third, the grid edge, and
    the amplitude b at the window's start."""
    eta_inf, b, T, edge = fit(s, table.mean(axis=0))
    change = b * (1 - math.exp(-(s[-1] - s[0]) / T))
    gap = eta_inf - float(table[:, last_mask].mean())
    return eta_inf, T, change, gap, edge, b


def analyse(t, table, end, boots, rng, noise_floor):
    """The point's row, and its fit (eta_inf, b, T) where the row reports one
    (else None), unrounded, for the plot."""
    n = table.shape[0]
    last_mask = t > 2 * end / 3
    last = [float(np.mean(row[last_mask])) for row in table]
    last_m, last_se = stat(last)
    row = {"runs": n, "end_s": f"{end:g}", "eta_last_third": f"{last_m:.4g}",
           "eta_last_third_se": f"{last_se:.3g}"}
    s = t - t[0]
    eta_inf, T, change, gap, edge, b = readings(s, table, last_mask)
    row["change"] = f"{change:.3g}"
    if n < MIN_RUNS:
        row["verdict"] = f"undecided ({n} runs)"
        return row, None
    draws = [readings(s, table[[rng.randrange(n) for _ in range(n)]], last_mask)
             for _ in range(boots)]
    # The bootstrap's spread underestimates the error of a mean of n runs by
    # sqrt((n - 1) / n); scaled back, as the jackknife would.
    scale = math.sqrt(n / (n - 1))

    def se(k):
        return scale * float(np.std([d[k] for d in draws], ddof=1))

    change_se = se(2)
    row["change_se"] = f"{change_se:.3g}"
    if abs(change) < max(2 * change_se, noise_floor):
        row["verdict"] = "flat"  # no change over the window beyond the seeds' scatter
        return row, None
    high = sum(d[4] == "high" for d in draws) / boots
    if edge == "high" or high > 0.5:
        row.update({"verdict": "no plateau in sight"})
        return row, None
    logT = np.log([d[1] for d in draws])
    T_lo, T_hi = (math.exp(v) for v in np.percentile(logT, [16, 84]))
    gap_se = se(3)
    row.update({"eta_inf": f"{eta_inf:.4g}", "eta_inf_se": f"{se(0):.3g}",
                "T_s": f"{T:.4g}", "T_lo_s": f"{T_lo:.4g}", "T_hi_s": f"{T_hi:.4g}",
                "T_edge": edge or "", "end_over_T": f"{end / T:.3g}",
                "gap": f"{gap:.3g}", "gap_se": f"{gap_se:.3g}"})
    edges = sum(d[4] is not None for d in draws) / boots
    if edge != "low" and (edges > EDGE_SHARE or (T_hi - T_lo) / 2 > T_RESOLVED * T):
        # The seeds do not pin the curve down: no gap read from it is evidence.
        row["verdict"] = "T unresolved"
    elif abs(gap) + 2 * gap_se < last_se:
        # What is left to relax is, at 95 %, smaller than the last third's own
        # error bar: the result would not move by running on.
        row["verdict"] = "relaxed"
    else:
        row["verdict"] = "still relaxing"
    return row, (eta_inf, b, T)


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
    fig.savefig(path + ".tmp.png", dpi=120)
    os.replace(path + ".tmp.png", path)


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
