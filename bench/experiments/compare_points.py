#!/usr/bin/python3
"""Two sweeps of one grid compared point by point: the mean of eta over a
time window of each run (from its kept time series, so that runs of
different lengths, or runs extended since, are read over the same window),
mean and standard error over seeds per point and sweep, and whether the two
agree within two combined standard errors (z = difference / combined SE).
Only points both sweeps hold are compared, each over the seeds it has, or with
--same-seeds over the seeds both have finished: a sweep continued as another
(i3_thetac_epsilon.sh LONG=1 reruns a window for longer, the same seeds) is read
run for run while it is under way.
--paired (which implies --same-seeds) takes the difference seed by seed and its
standard error from the spread of those differences: for runs that continue one
another, or one workdir's two windows, where a seed's run is high or low in both
and the two sweeps' errors combined would overstate the error of the difference.
--ignore KEY leaves a key out of the points of both sweeps: one that a sweep
holds at a single value but names in its grid where the other does not
(box.side in the runs from a full trap); a sweep with two values of it is
refused, since its points would be pooled.

  bench/experiments/compare_points.py docs/data/sweeps/kick_friction_strong_19l.d \\
      docs/data/sweeps/kick_strong_sweep035_19l.d --only epsilon=0.7,0.8 --window 600 900
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.cli import only_values  # noqa: E402
from abrods.analysis.compare import runs_of, z_of  # noqa: E402
from abrods.analysis.stats import mean_se as stat  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("reference")
    ap.add_argument("other")
    ap.add_argument("--only", action="append", default=[], metavar="KEY=V1,V2",
                    help="compare only points with these values (repeatable)")
    ap.add_argument("--window", nargs=2, type=float, metavar=("T0", "T1"), required=True,
                    help="the time window (s] of each run to average")
    ap.add_argument("--other-window", nargs=2, type=float, metavar=("T0", "T1"),
                    help="average the other sweep over this window instead (runs of other "
                         "lengths: each sweep over its own last third); one workdir given twice "
                         "keeps only runs with samples in both windows, to compare each run's "
                         "early and late eta (seed by seed with --paired)")
    ap.add_argument("--same-seeds", action="store_true",
                    help="compare each point over the seeds both sweeps have finished")
    ap.add_argument("--paired", action="store_true",
                    help="with the seeds both have: difference and SE from the seed-by-seed "
                         "differences (implies --same-seeds)")
    ap.add_argument("--column", default="eta[1]")
    ap.add_argument("--ignore", action="append", default=[], metavar="KEY",
                    help="leave KEY out of both sweeps' points (each must hold one value of it)")
    a = ap.parse_args()
    only = only_values(a.only, "compare_points")
    t0, t1 = a.window
    w2 = tuple(a.other_window) if a.other_window else (t0, t1)
    # Seed by seed only within one workdir: two sweeps' runs may differ in length.
    paired = bool(a.other_window) and os.path.realpath(a.reference) == os.path.realpath(a.other)
    try:
        ref = runs_of(a.reference, only, t0, t1, a.column, w2 if paired else None, a.ignore)
        oth = runs_of(a.other, only, *w2, a.column, (t0, t1) if paired else None, a.ignore)
    except ValueError as e:
        sys.exit(f"compare_points: {e}")
    if a.same_seeds or a.paired:
        for key in set(ref) & set(oth):
            both = ref[key].keys() & oth[key].keys()
            ref[key] = {s: m for s, m in ref[key].items() if s in both}
            oth[key] = {s: m for s, m in oth[key].items() if s in both}
    common = sorted((k for k in set(ref) & set(oth) if ref[k] and oth[k]),
                    key=lambda k: [(n, float(v)) for n, v in k])
    if not common:
        print("compare_points: no point is in both sweeps yet", file=sys.stderr)
        return 2
    names = [os.path.basename(os.path.normpath(d)) for d in (a.reference, a.other)]
    if a.other_window:
        names = [f"{names[0]} {t0:g}–{t1:g} s", f"{names[1]} {w2[0]:g}–{w2[1]:g} s"]
    diff = "difference, seed by seed (± SE)" if a.paired else "difference"
    print(f"| point | {names[0]}: η (seeds) | {names[1]}: η (seeds) | {diff} | agree (z) |")
    print("| --- | --- | --- | --- | --- |")
    for key in common:
        (m1, s1), (m2, s2) = stat(list(ref[key].values())), stat(list(oth[key].values()))
        if a.paired:
            d, se = stat([oth[key][s] - ref[key][s] for s in ref[key]])
            shown = f"{d:+.3f} ± {se:.3f}"
        else:
            d, se = m2 - m1, math.hypot(s1, s2)
            shown = f"{d:+.3f}"
        z = z_of(d, se)
        verdict = "undecided" if math.isnan(z) else ("yes" if abs(z) < 2 else "no")
        point = ", ".join(f"{k}={v}" for k, v in key)
        print(f"| {point} | {m1:.3f} ± {s1:.3f} ({len(ref[key])}) | {m2:.3f} ± {s2:.3f} "
              f"({len(oth[key])}) | {shown} | {verdict} ({z:.1f}) |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
