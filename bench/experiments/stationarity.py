#!/usr/bin/python3
"""Is each run stationary? For every time series an abrods-sweep --timeseries
workdir holds (NAME.ts.csv.gz), eta's mean over the middle third of the run
against its mean over the last third, each with a batch-means standard
error (the third cut into --batches equal blocks, so that correlated samples
do not shrink the error), and z = (last - middle) / sqrt(se_mid^2 + se_last^2).
A run counts as stationary when |z| < --z-max (2 by default). Writes one row
per run (its parameters from the file name) and prints the count.

  bench/experiments/stationarity.py docs/data/sweeps/conv_default.d --out docs/data/sweeps/conv_default_stationarity.csv
"""
import argparse
import csv
import glob
import gzip
import math
import os
import re
import sys


def batch_mean_se(xs, batches):
    n = len(xs) // batches
    if n < 1 or batches < 2:
        return sum(xs) / len(xs), float("nan")
    means = [sum(xs[k * n:(k + 1) * n]) / n for k in range(batches)]
    m = sum(means) / batches
    var = sum((x - m) ** 2 for x in means) / (batches - 1)
    return sum(xs) / len(xs), math.sqrt(var / batches)


def params_of(name):
    base = os.path.basename(name)[:-len(".ts.csv.gz")]
    return dict(kv.split("=", 1) for kv in base.split(","))


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("workdir", nargs="+")
    ap.add_argument("--column", default="eta[1]")
    ap.add_argument("--batches", type=int, default=5)
    ap.add_argument("--z-max", type=float, default=2.0)
    ap.add_argument("--out", help="CSV to write (default: stdout)")
    a = ap.parse_args()
    rows = []
    for d in a.workdir:
        files = sorted(glob.glob(os.path.join(d, "*.ts.csv.gz")))
        if not files:
            print(f"stationarity: {d}: no *.ts.csv.gz (run abrods-sweep with --timeseries)",
                  file=sys.stderr)
            return 2
        for path in files:
            with gzip.open(path, "rt") as f:
                series = list(csv.DictReader(f))
            t = [float(r["time[s]"]) for r in series]
            x = [float(r[a.column]) for r in series]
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
    fields = []
    for r in rows:
        fields += [k for k in r if k not in fields]
    out = open(a.out + ".tmp", "w", newline="") if a.out else sys.stdout
    w = csv.DictWriter(out, fieldnames=fields)
    w.writeheader()
    w.writerows(rows)
    if a.out:
        out.close()
        os.replace(a.out + ".tmp", a.out)
    good = sum(r["stationary"] == "true" for r in rows)
    print(f"stationarity: {good} of {len(rows)} runs with |z| < {a.z_max:g} "
          f"(middle third against last third of {a.column})", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
