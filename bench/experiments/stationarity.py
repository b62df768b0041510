#!/usr/bin/python3
"""Is each run stationary? For every time series an abrods-sweep --timeseries
workdir holds (NAME.ts.csv.gz), eta's mean over the middle third of the run
against its mean over the last third, each with a batch-means standard
error (the third cut into --batches equal blocks, so that correlated samples
do not shrink the error), and z = (last - middle) / sqrt(se_mid^2 + se_last^2).
A run counts as stationary when |z| < --z-max (2 by default). Writes one row
per run (its parameters from the file name) and prints the count.

A frozen plug has no spread within a run, so a run's batch errors vanish and
its z says nothing. --by-point FILE tests the ensemble instead: per parameter
point (seeds pooled), the paired difference d = last - middle of each run,
its mean over the runs with the standard error of their spread (independent
seeds: an honest error), and z = mean(d) / se; printed as a table and written
to FILE. A point is stationary when |z| < --z-max; with one run, undecided.
A slow drift shared by every seed (a plug compacting by a rod or two) can give
a large z from a tiny difference, so the table also says whether |mean(d)| is
smaller than the standard error over seeds of the last third's mean, the
error bar the point's result carries ("drift within error").

  bench/experiments/stationarity.py docs/data/sweeps/conv_default.d --out docs/data/sweeps/conv_default_stationarity.csv
"""
import argparse
import glob
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.cli import only_values  # noqa: E402
from abrods.analysis.runs import params_of, point_kept, point_of, series_of  # noqa: E402
from abrods.analysis.stationarity import batch_mean_se  # noqa: E402
from abrods.analysis.tables import columns_of, markdown, write_rows  # noqa: E402


# Columns a per-run row adds to its parameters (the rest of a row is its point).
RESULT_COLUMNS = ("duration_s", "mid_mean", "mid_se", "last_mean", "last_se", "z", "stationary")

# Columns a per-point row adds to its point.
POINT_COLUMNS = ("runs", "mid_mean", "last_mean", "last_se", "diff_mean", "diff_se", "z",
                 "stationary", "drift_within_error")


def by_point(rows, path, z_max):
    """Seeds pooled: the paired last-minus-middle difference over independent runs."""
    groups = {}
    for r in rows:
        key = tuple((k, v) for k, v in r.items()
                    if k not in ("seed",) and k not in RESULT_COLUMNS)
        groups.setdefault(key, []).append(r)
    out = []
    for key, g in groups.items():
        d = [float(r["last_mean"]) - float(r["mid_mean"]) for r in g]
        n = len(d)
        mean = sum(d) / n
        se = math.sqrt(sum((x - mean) ** 2 for x in d) / (n - 1) / n) if n > 1 else float("nan")
        z = mean / se if se > 0 else (0.0 if mean == 0 else math.inf) if n > 1 else float("nan")
        verdict = "undecided" if n < 2 else str(abs(z) < z_max).lower()
        last = [float(r["last_mean"]) for r in g]
        last_mean = sum(last) / n
        last_se = (math.sqrt(sum((x - last_mean) ** 2 for x in last) / (n - 1) / n)
                   if n > 1 else float("nan"))
        within = "undecided" if n < 2 else str(abs(mean) < last_se).lower()
        row = dict(key)
        row.update({"runs": n,
                    "mid_mean": f"{sum(float(r['mid_mean']) for r in g) / n:.4g}",
                    "last_mean": f"{last_mean:.4g}", "last_se": f"{last_se:.3g}",
                    "diff_mean": f"{mean:.3g}", "diff_se": f"{se:.3g}", "z": f"{z:.3g}",
                    "stationary": verdict, "drift_within_error": within})
        out.append(row)
    write_rows(path, out)
    fields = columns_of(out)
    lines = []
    for r in out:
        # Workdirs with different grid keys: a point names only its own.
        point = ", ".join(f"{k}={r[k]}" for k in fields
                          if k not in POINT_COLUMNS and r.get(k, "") != "")
        lines.append([point, r["runs"], r["mid_mean"], f"{r['last_mean']} ± {r['last_se']}",
                      f"{r['diff_mean']} ± {r['diff_se']}", r["z"], r["stationary"],
                      r["drift_within_error"]])
    print(markdown(["point", "runs", "middle third", "last third (± SE over seeds)", "last - middle", "z",
                    "stationary", "drift within error"], lines), end="")


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("workdir", nargs="+")
    ap.add_argument("--column", default="eta[1]")
    ap.add_argument("--batches", type=int, default=5)
    ap.add_argument("--z-max", type=float, default=2.0)
    ap.add_argument("--out", help="CSV to write (default: stdout)")
    ap.add_argument("--by-point", metavar="FILE",
                    help="also test each parameter point over its seeds; CSV to write")
    ap.add_argument("--only", action="append", default=[], metavar="KEY=V1,V2",
                    help="only points with these values (repeatable)")
    a = ap.parse_args()
    only = only_values(a.only, "stationarity")
    rows = []
    for d in a.workdir:
        files = [f for f in sorted(glob.glob(os.path.join(d, "*.ts.csv.gz"))) if point_kept(point_of(f), only)]
        if not files:
            # A sweep not begun yet beside others that have: said, and left out.
            print(f"stationarity: {d}: no *.ts.csv.gz (run abrods-sweep with --timeseries)",
                  file=sys.stderr)
            continue
        for path in files:
            samples = series_of(path, a.column)
            if not samples:
                print(f"stationarity: {path}: no samples, left out", file=sys.stderr)
                continue
            t, x = zip(*samples)
            end = t[-1]
            mid = [xi for ti, xi in zip(t, x) if end / 3 < ti <= 2 * end / 3]
            last = [xi for ti, xi in zip(t, x) if ti > 2 * end / 3]
            m1, s1 = batch_mean_se(mid, a.batches)
            m2, s2 = batch_mean_se(last, a.batches)
            se = math.hypot(s1, s2)
            z = (m2 - m1) / se if se > 0 else (0.0 if m1 == m2 else math.inf)
            row = {"workdir": os.path.basename(os.path.normpath(d))}
            row.update(params_of(path))
            row.update({"duration_s": f"{end:g}", "mid_mean": f"{m1:.6g}", "mid_se": f"{s1:.3g}",
                        "last_mean": f"{m2:.6g}", "last_se": f"{s2:.3g}", "z": f"{z:.3g}",
                        "stationary": str(abs(z) < a.z_max).lower()})
            rows.append(row)
    if not rows:
        print("stationarity: no runs", file=sys.stderr)
        return 2
    write_rows(a.out, rows)
    if a.by_point:
        by_point(rows, a.by_point, a.z_max)
    good = sum(r["stationary"] == "true" for r in rows)
    print(f"stationarity: {good} of {len(rows)} runs with |z| < {a.z_max:g} "
          f"(middle third against last third of {a.column})", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
