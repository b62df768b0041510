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
import csv
import functools
import glob
import gzip
import math
import os
import sys

from csv_out import columns_of, write_rows


def batch_mean_se(xs, batches):
    n = len(xs) // batches
    if n < 1 or batches < 2:
        return sum(xs) / len(xs), float("nan")
    means = [sum(xs[k * n:(k + 1) * n]) / n for k in range(batches)]
    m = sum(means) / batches
    var = sum((x - m) ** 2 for x in means) / (batches - 1)
    return sum(xs) / len(xs), math.sqrt(var / batches)


# Columns a per-run row adds to its parameters (the rest of a row is its point).
RESULT_COLUMNS = ("duration_s", "mid_mean", "mid_se", "last_mean", "last_se", "z", "stationary")

# Columns a per-point row adds to its point.
POINT_COLUMNS = ("runs", "mid_mean", "last_mean", "last_se", "diff_mean", "diff_se", "z",
                 "stationary", "drift_within_error")


@functools.lru_cache(maxsize=None)
def series_of(path, column):
    """A run's (time, value) samples, read once however many windows and sweeps ask."""
    with gzip.open(path, "rt") as f:
        return tuple((float(r["time[s]"]), float(r[column])) for r in csv.DictReader(f))


def params_of(name):
    """A run's parameters from its file's name (KEY=VALUE,...), a time series
    (NAME.ts.csv.gz) or a per-run summary (NAME.csv)."""
    base = os.path.basename(name)
    for suffix in (".ts.csv.gz", ".csv"):
        if base.endswith(suffix):
            base = base[:-len(suffix)]
            break
    return dict(kv.split("=", 1) for kv in base.split(","))


def run_summaries(workdir):
    """A workdir's finished runs' summaries (NAME.csv): not the time series, and not the
    temporaries of a run in progress (abrods-sweep names them tmp*)."""
    return [f for f in sorted(glob.glob(os.path.join(workdir, "*.csv")))
            if not f.endswith(".ts.csv") and not os.path.basename(f).startswith("tmp")]


def only_values(items, tool):
    """The --only KEY=V1,V2 options (repeatable) as {key: {values}}; exits,
    naming the tool and the option, on one that is not KEY=V1,V2."""
    only = {}
    for item in items:
        k, sep, v = item.partition("=")
        if not sep or not k or not v or "" in v.split(","):
            sys.exit(f"{tool}: --only {item!r}: give KEY=V1,V2")
        only[k] = set(v.split(","))
    return only


def workdir_labels(items, tool):
    """The --label DIR=NAME options (repeatable) as {DIR's base name: NAME}, as the tools name a
    workdir by its base name; exits, naming the tool, on one that is not DIR=NAME."""
    labels = {}
    for item in items:
        d, sep, name = item.partition("=")
        if not (sep and d and name):
            sys.exit(f"{tool}: --label {item!r}: give DIR=NAME")
        labels[os.path.basename(os.path.normpath(d))] = name
    return labels


def point_of(path):
    """The parameters of the run at path (a time series), its seed left out."""
    p = params_of(path)
    p.pop("seed", None)
    return p


def point_kept(point, only):
    """Whether a point (point_of) has the values --only asks for."""
    return all(point.get(k) in vs for k, vs in only.items())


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
    print("| point | runs | middle third | last third (± SE over seeds) | last - middle | z | "
          "stationary | drift within error |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in out:
        # Workdirs with different grid keys: a point names only its own.
        point = ", ".join(f"{k}={r[k]}" for k in fields
                          if k not in POINT_COLUMNS and r.get(k, "") != "")
        print(f"| {point} | {r['runs']} | {r['mid_mean']} | {r['last_mean']} ± {r['last_se']} | "
              f"{r['diff_mean']} ± {r['diff_se']} | {r['z']} | {r['stationary']} | "
              f"{r['drift_within_error']} |")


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
