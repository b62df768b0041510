#!/usr/bin/python3
"""How deep the contacts of a sweep's runs went: from the time series that
abrods-sweep --timeseries keeps with --output.overlaps true (columns
overlap_p90[mm] and overlap_max[mm], measured at the exact poses of each
sample), per workdir and point (seeds pooled), the samples after --skip
seconds (and up to --until) (the placement's first contacts left out), the worst sample, the
fraction of samples whose deepest contact exceeds 0.2 and 0.3 mm, and the
median of the samples' 90th percentiles. The contact target of
docs/model.md is 90 % of touching points within 0.05 mm and none deeper than
0.2 mm.

  bench/experiments/overlap_tails.py docs/data/sweeps/kick_friction_strong_19l.d [--by epsilon]

--only KEY=V1,V2 keeps the points with those values; --eta-above X keeps the
samples whose eta exceeds X (those with a plug in the trap); --by-eta W pools
each workdir's points and gives a row per band of the sample's eta, W wide
(how the tail grows with the plug).
"""
import argparse
import csv
import math
import glob
import gzip
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.cli import only_values  # noqa: E402
from abrods.analysis.overlaps import overlap_tail  # noqa: E402
from abrods.analysis.runs import point_kept, point_of  # noqa: E402
from abrods.analysis.tables import markdown  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("workdir", nargs="+")
    ap.add_argument("--skip", type=float, default=50.0, help="samples before this time are left out [50 s]")
    ap.add_argument("--until", type=float, default=math.inf,
                    help="samples after this time are left out, so that runs of different "
                         "lengths compare over the same span [none]")
    ap.add_argument("--by", default=None,
                    help="pool over every key but this one (and the seed), e.g. epsilon "
                         "[default: a row per point]")
    ap.add_argument("--only", action="append", default=[], metavar="KEY=V1,V2",
                    help="only points with these values (repeatable)")
    ap.add_argument("--eta-above", type=float, default=-math.inf,
                    help="only samples whose eta[1] exceeds this [all]")
    ap.add_argument("--by-eta", type=float, metavar="W",
                    help="a row per band of the sample's eta, W wide, points pooled")
    a = ap.parse_args()
    if a.by_eta is not None and not 0 < a.by_eta <= 1:
        sys.exit(f"overlap_tails: --by-eta {a.by_eta}: give a band width 0 < W <= 1")
    only = only_values(a.only, "overlap_tails")
    groups = {}
    for d in a.workdir:
        files = sorted(glob.glob(os.path.join(d, "*.ts.csv.gz")))
        if not files:
            print(f"overlap_tails: {d}: no *.ts.csv.gz", file=sys.stderr)
            return 2
        for path in files:
            p = point_of(path)
            if not point_kept(p, only):
                continue
            work = os.path.basename(os.path.normpath(d))
            point = f"{a.by}={p.get(a.by, '')}" if a.by else ", ".join(f"{k}={v}" for k, v in p.items())
            with gzip.open(path, "rt") as f:
                rows = [r for r in csv.DictReader(f) if a.skip < float(r["time[s]"]) <= a.until
                        and float(r["eta[1]"]) > a.eta_above]
            if rows and "overlap_max[mm]" not in rows[0]:
                print(f"overlap_tails: {path}: no overlap columns (run with --output.overlaps true)",
                      file=sys.stderr)
                return 2
            by_key = {}
            for r in rows:
                if a.by_eta is None:
                    key = (work, point)
                else:
                    band = min(int(float(r["eta[1]"]) / a.by_eta), int(math.ceil(1 / a.by_eta)) - 1)
                    key = (work, f"eta {band * a.by_eta:.2f}-{(band + 1) * a.by_eta:.2f}")
                by_key.setdefault(key, []).append(r)
            for key, rs in by_key.items():
                g = groups.setdefault(key, {"max": [], "p90": [], "runs": 0})
                g["runs"] += 1
                g["max"] += [float(r["overlap_max[mm]"]) for r in rs]
                g["p90"] += [float(r["overlap_p90[mm]"]) for r in rs]
    lines = []
    for (work, point), g in sorted(groups.items()):
        if not g["max"]:
            continue
        t = overlap_tail(g["max"], g["p90"])
        lines.append([work, point, g["runs"], t.samples, f"{t.worst_mm:.3f}", f"{t.deeper_than_02:.3f}",
                      f"{t.deeper_than_03:.4f}", f"{t.median_p90_mm:.4f}"])
    print(markdown(["workdir", "point", "runs", "samples", "worst (mm)", "samples deeper than 0.2 mm",
                    "deeper than 0.3 mm", "median p90 (mm)"], lines), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
