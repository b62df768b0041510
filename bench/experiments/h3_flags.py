#!/usr/bin/python3
"""(h3)'s choice of contact setting, measured: one run at the sweep's hardest
point (epsilon = 0.8, 100 deg, kick noise with impact friction) per contact
setting, its contacts read from the time series (--output.overlaps true) over
t > --skip, and its cost in CPU seconds. The settings run in turn, --rounds
times, so that the cost ratios come from runs alternated back to back; the
load average at the start of each run is kept beside it. The contact columns
are the same in every round (a run is reproducible), which the table checks.

  bench/experiments/h3_flags.py --binary /tmp/abrods-a21c0cc/abrods \\
      --out docs/data/sweeps/h3_flags.csv        # runs them (~2 CPU-minutes a round)
  bench/experiments/h3_flags.py --table docs/data/sweeps/h3_flags.csv
"""
import argparse
import csv
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.tables import write_rows  # noqa: E402


POINT = ["--trap.theta", "100", "--tau", "inf", "--kick-persistence", "friction", "--epsilon", "0.8",
         "--output.overlaps", "true", "--output.sample-every", "2"]
SETTINGS = [("(defaults: turn sweep 0.07 cm, 24 substeps)", []),
            ("--substeps 48", ["--substeps", "48"]),
            ("--engine.turn-sweep 0.035", ["--engine.turn-sweep", "0.035"]),
            ("--engine.turn-sweep 0.035 --substeps 48", ["--engine.turn-sweep", "0.035", "--substeps", "48"])]
DEEP_MM = 0.2


def cpu_of_children():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run(binary, flags, duration, skip, scratch):
    series = os.path.join(scratch, "ts.csv")
    load = os.getloadavg()[0]
    cpu = cpu_of_children()
    p = subprocess.run([binary, *POINT, "--duration", f"{duration:g}", "--output.timeseries", series,
                        "--output.summary", "", *flags], capture_output=True, text=True)
    cpu = cpu_of_children() - cpu
    if p.returncode != 0:
        sys.exit(f"h3_flags: {binary} {' '.join(flags)} failed ({p.returncode}): {p.stderr.strip()}")
    m = re.search(r"([0-9.]+) Box2D steps per step", p.stdout + p.stderr)
    if not m:
        sys.exit(f"h3_flags: {binary} printed no 'Box2D steps per step' line")
    with open(series) as f:
        rows = [r for r in csv.DictReader(f) if float(r["time[s]"]) > skip]
    if not rows:
        sys.exit(f"h3_flags: no samples after --skip {skip:g} s in a {duration:g} s run")
    worst = [float(r["overlap_max[mm]"]) for r in rows]
    return {"box2d_steps_per_step": m.group(1), "worst_mm": f"{max(worst):.4g}",
            "deeper_than_0.2mm": f"{sum(x > DEEP_MM for x in worst) / len(worst):.4g}",
            "median_p90_mm": f"{statistics.median(float(r['overlap_p90[mm]']) for r in rows):.4g}",
            "samples": len(rows), "cpu_s": f"{cpu:.3f}", "load1": f"{load:.2f}"}


def measure(a):
    rows = []
    with tempfile.TemporaryDirectory() as scratch:
        for k in range(1, a.rounds + 1):
            for name, flags in SETTINGS:
                r = run(a.binary, flags, a.duration, a.skip, scratch)
                rows.append({"setting": name, "round": k, "duration_s": f"{a.duration:g}", **r})
                print(f"h3_flags: round {k}, {name}: {r['cpu_s']} CPU s", file=sys.stderr)
    write_rows(a.out, rows)


def table(path):
    if not os.path.isfile(path):
        sys.exit(f"h3_flags: --table {path}: no such file")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"h3_flags: {path}: no rows")
    by = {}
    for r in rows:
        by.setdefault(r["setting"], []).append(r)
    contact = ("box2d_steps_per_step", "worst_mm", "deeper_than_0.2mm", "median_p90_mm")
    for name, rs in by.items():
        if len({tuple(r[c] for c in contact) for r in rs}) != 1:
            sys.exit(f"h3_flags: {path}: {name}: the rounds' contacts differ (not reproducible)")
    base = statistics.mean(float(r["cpu_s"]) for r in by[SETTINGS[0][0]])
    print("| flags | Box2D steps per step | worst contact (mm) | samples deeper than 0.2 mm | "
          "median p90 (mm) | CPU time (ratio, ± SE over rounds) |")
    print("| --- | --- | --- | --- | --- | --- |")
    for name, rs in by.items():
        ratios = [float(r["cpu_s"]) / base for r in rs]
        se = statistics.stdev(ratios) / len(ratios) ** 0.5 if len(ratios) > 1 else float("nan")
        r = rs[0]
        print(f"| {name} | {r['box2d_steps_per_step']} | {r['worst_mm']} | {r['deeper_than_0.2mm']} | "
              f"{r['median_p90_mm']} | {statistics.mean(ratios):.2f} ± {se:.2f} |")
    loads = [float(r["load1"]) for r in rows]
    print(f"h3_flags: {len(rows) // len(by)} rounds of {len(by)} runs of {rows[0]['duration_s']} s, "
          f"alternated; load average {min(loads):.1f}–{max(loads):.1f} at their starts", file=sys.stderr)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", help="abrods to run (with --out)")
    ap.add_argument("--out", help="CSV to write the runs to")
    ap.add_argument("--table", metavar="CSV", help="print the table from a CSV this wrote")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--duration", type=float, default=200.0, help="run length (s)")
    ap.add_argument("--skip", type=float, default=50.0, help="leave out samples up to this time (s)")
    a = ap.parse_args()
    if a.table:
        table(a.table)
        return 0
    if not (a.binary and a.out):
        sys.exit("h3_flags: give --binary and --out to run, or --table CSV to print")
    if a.rounds < 1:
        sys.exit(f"h3_flags: --rounds {a.rounds}: give 1 or more")
    if not 0 <= a.skip < a.duration:
        sys.exit(f"h3_flags: --skip {a.skip:g}: give 0 <= skip < --duration ({a.duration:g} s)")
    measure(a)
    return 0


if __name__ == "__main__":
    sys.exit(main())
