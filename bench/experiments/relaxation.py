#!/usr/bin/python3
"""How far each point's runs are from their stationary state. Per parameter
point of an abrods-sweep --timeseries workdir (seeds pooled), the mean series
of eta over the runs, fitted from --from (default: a third of the shortest
run) to the shortest run's end by a single exponential approach

    eta(t) = eta_inf - b exp(-t / T),

with standard errors for eta_inf and T from a bootstrap over the seeds (runs
drawn with replacement, --bootstrap times, each refitted), so that the error
bars are those of independent runs, not of correlated samples.

The single exponential is an assumption, not a law: a trap filled by rods
diffusing in from a finite box approaches its plug exponentially once the
plug has nucleated (the free rods are used up at a rate proportional to their
number), but nucleation and the plug's own rearrangements are not
exponential. So the fit says how long the relaxation is (T, and the run's
length in units of T) and how far the last third still is from where the
curve is heading (gap = eta_inf - last third), not what eta is at t = inf.
A point whose fit puts T beyond ten times the fitted span has no plateau in
sight ("no plateau in sight"); one with no trend at all (|b| below the
series' noise) is "flat"; one whose T the seeds do not pin down (bootstrap
error above half of T, or fits failing) is "T unresolved", whatever its gap.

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

from compare_points import series_of
from csv_out import write_rows
from plug_events import order
from stationarity import params_of
from summarize_points import stat


# A relaxation time is resolved when the bootstrap's error on it is below
# this fraction of it.
T_RESOLVED = 0.5


def approach(t, eta_inf, b, T):
    return eta_inf - b * np.exp(-t / T)


def linear_part(t, y, T):
    """For a fixed T the model is linear in (eta_inf, b): their least-squares
    values and the residual sum of squares."""
    A = np.column_stack([np.ones_like(t), -np.exp(-t / T)])
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    r = y - A @ coef
    return float(coef[0]), float(coef[1]), float(r @ r)


def fit(t, y):
    """(eta_inf, b, T) of the exponential approach by least squares, T found
    by minimising the residual over a log grid from span / 100 to 100 span
    and refined by golden section (the other two are linear given T), or
    None when the series is too short. A T at the grid's top means the curve
    is a line, at its bottom a step: neither says how long the relaxation is."""
    if len(t) < 3:
        return None
    span = t[-1] - t[0]
    logs = np.linspace(math.log(span / 100), math.log(100 * span), 241)
    rss = [linear_part(t, y, math.exp(g))[2] for g in logs]
    k = int(np.argmin(rss))
    lo, hi = logs[max(k - 1, 0)], logs[min(k + 1, len(logs) - 1)]
    golden = (math.sqrt(5) - 1) / 2
    for _ in range(40):
        a, b = hi - golden * (hi - lo), lo + golden * (hi - lo)
        if linear_part(t, y, math.exp(a))[2] < linear_part(t, y, math.exp(b))[2]:
            hi = b
        else:
            lo = a
    T = math.exp((lo + hi) / 2)
    eta_inf, amp, _ = linear_part(t, y, T)
    return eta_inf, amp, T


def point_series(paths, column, t_from):
    """The runs' samples on the time grid they share, from t_from to the shortest run's end."""
    runs = [series_of(p, column) for p in paths]
    end = min(s[-1][0] for s in runs)
    grid = [t for t, _ in runs[0] if t_from <= t <= end]
    table = []
    for s in runs:
        d = dict(s)
        if any(t not in d for t in grid):
            return None, None, end  # sampled on other grids: not pooled
        table.append([d[t] for t in grid])
    return np.array(grid), np.array(table), end


def analyse(t, table, end, boots, rng, noise_floor):
    n = table.shape[0]
    mean = table.mean(axis=0)
    last = [float(np.mean(row[t > 2 * end / 3])) for row in table]
    last_m, last_se = stat(last)
    row = {"runs": n, "end_s": f"{end:g}", "eta_last_third": f"{last_m:.4g}",
           "eta_last_third_se": f"{last_se:.3g}"}
    p = fit(t, mean)
    span = t[-1] - t[0]
    # The series' own noise: the spread of the pooled mean about its fit.
    if p is None:
        row["verdict"] = "no fit"
        return row
    resid = float(np.std(mean - approach(t, *p)))
    if abs(p[1]) * (math.exp(-t[0] / p[2]) - math.exp(-t[-1] / p[2])) < max(3 * resid, noise_floor):
        row["verdict"] = "flat"
        return row
    if p[2] > 10 * span:
        row.update({"T_s": f"{p[2]:.4g}", "verdict": "no plateau in sight"})
        return row
    fits = []
    for _ in range(boots):
        pick = [rng.randrange(n) for _ in range(n)]
        q = fit(t, table[pick].mean(axis=0))
        if q is not None:
            fits.append(q)
    inf_se = float(np.std([q[0] for q in fits], ddof=1)) if len(fits) > 1 else float("nan")
    T_se = float(np.std([q[2] for q in fits], ddof=1)) if len(fits) > 1 else float("nan")
    gap = p[0] - last_m
    row.update({"eta_inf": f"{p[0]:.4g}", "eta_inf_se": f"{inf_se:.3g}", "T_s": f"{p[2]:.4g}",
                "T_se": f"{T_se:.3g}", "end_over_T": f"{end / p[2]:.3g}",
                "gap": f"{gap:.3g}"})
    if len(fits) < 0.9 * boots or not T_se < T_RESOLVED * p[2]:
        # The seeds do not pin the curve down: a gap within such an error
        # bar is no evidence of having relaxed.
        row["verdict"] = "T unresolved"
    else:
        row["verdict"] = "relaxed" if abs(gap) < max(last_se, inf_se) else "still relaxing"
    return row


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
    a = ap.parse_args()
    only = {}
    for o in a.only:
        k, _, vs = o.partition("=")
        only[k] = vs.split(",")
    rng = random.Random(a.seed)
    rows = []
    for d in a.workdir:
        points = {}
        for path in sorted(glob.glob(os.path.join(d, "*.ts.csv.gz"))):
            if not os.path.exists(path[:-len(".ts.csv.gz")] + ".csv"):
                continue  # under way: its series is not final
            p = params_of(path)
            p.pop("seed", None)
            if any(p.get(k) not in vs for k, vs in only.items()):
                continue
            points.setdefault(tuple(p.items()), []).append(path)
        if not points:
            print(f"relaxation: {d}: no finished runs with time series", file=sys.stderr)
            return 2
        for key in sorted(points, key=lambda k: [order(v) for _, v in k]):
            paths = points[key]
            row = {"workdir": os.path.basename(os.path.normpath(d))}
            row.update(dict(key))
            end = min(series_of(p, a.column)[-1][0] for p in paths)
            t, table, end = point_series(paths, a.column, a.t_from if a.t_from is not None else end / 3)
            if t is None or len(t) < 10:
                row.update({"runs": len(paths), "end_s": f"{end:g}", "verdict": "too few samples"})
            else:
                row.update(analyse(t, table, end, a.bootstrap, rng, a.noise_floor))
            rows.append(row)
    if a.out:
        write_rows(a.out, rows)
    print("| workdir | point | runs | end (s) | last third (± SE) | eta_inf (± SE) | T (s, ± SE) | "
          "end / T | gap | verdict |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    skip = {"workdir", "runs", "end_s", "eta_last_third", "eta_last_third_se", "eta_inf",
            "eta_inf_se", "T_s", "T_se", "end_over_T", "gap", "verdict"}
    for r in rows:
        point = ", ".join(f"{k}={v}" for k, v in r.items() if k not in skip)
        last = (f"{float(r['eta_last_third']):.3f} ± {float(r['eta_last_third_se']):.3f}"
                if "eta_last_third" in r else "-")
        inf = f"{float(r['eta_inf']):.3f} ± {float(r['eta_inf_se']):.3f}" if "eta_inf" in r else "-"
        T = (f"{float(r['T_s']):.0f} ± {float(r['T_se']):.0f}" if "T_se" in r
             else f"{float(r['T_s']):.0f}" if "T_s" in r else "-")
        print(f"| {r['workdir']} | {point} | {r['runs']} | {r['end_s']} | {last} | {inf} | {T} | "
              f"{r.get('end_over_T', '-')} | {r.get('gap', '-')} | {r['verdict']} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
