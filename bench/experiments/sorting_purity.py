#!/usr/bin/python3
"""How well a trap sorts a two-species mixture, per parameter point of
abrods-sweep workdirs (seeds pooled): the rods of each species at rest in the
trap (the summary's n_rest_<species>_mean, averaged over the run's averaging
window), and the purity of the first species among them,

    purity = n_rest_first / (n_rest_first + n_rest_second),

per run, then mean and standard error over the runs (seeds independent). A
run with no rod at rest in the trap has no purity: it is counted, not
averaged. A run with few rods at rest weighs as much as one with many, so
the pooled purity (the point's mean counts' ratio) is given beside it. Where
the runs kept their time series (NAME.ts.csv.gz), the purity's stationarity:
each run's purity over the last third minus the middle third (rods at rest
summed over each third's samples), mean ± SE over runs, and "beyond error"
where it exceeds the standard error of the last third's purity. Beside it, the first species' share of the whole mixture (the
purity of a trap that does not sort) and the selectivity, the ratio of the
two species' trapped fractions (n_rest / count per species, the counts
given by --counts, the first named being the "first" species), which is 1
for no sorting.

  bench/experiments/sorting_purity.py docs/data/sweeps/sorting_AA_19.d --counts A=150,B=225
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.runs import run_summaries, value_order as order  # noqa: E402
from abrods.analysis.sorting import purity_drift, run_params, species_of  # noqa: E402
from abrods.analysis.stats import mean_se as stat  # noqa: E402
from abrods.analysis.tables import write_rows  # noqa: E402


def fmt(m, se, digits):
    if math.isnan(m):
        return "-"
    return f"{m:.{digits}f} ± {se:.{digits}f}" if not math.isnan(se) else f"{m:.{digits}f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("workdir", nargs="+")
    ap.add_argument("--counts", required=True, metavar="A=150,B=225",
                    help="each species' rod count in the mixture")
    ap.add_argument("--out", help="CSV to write, a row per point")
    a = ap.parse_args()
    try:
        counts = {k.strip(): int(v) for k, v in (kv.split("=", 1) for kv in a.counts.split(","))}
    except ValueError:
        sys.exit(f"sorting_purity: --counts {a.counts}: give NAME=COUNT,NAME=COUNT")
    if len(counts) != 2 or min(counts.values()) < 1:
        sys.exit(f"sorting_purity: --counts {a.counts}: two species, each with at least one rod")
    rows = []
    for d in a.workdir:
        points = {}
        for path in run_summaries(d):
            p = run_params(path)
            if p is None:
                print(f"sorting_purity: {path}: not a run's summary, left out", file=sys.stderr)
                continue
            with open(path) as f:
                run = next(csv.DictReader(f), None)
            if run is None:
                continue
            names = species_of(run)
            if sorted(names) != sorted(counts):
                sys.exit(f"sorting_purity: {path}: species {', '.join(names)}, "
                         f"but --counts names {', '.join(counts)}")
            p.pop("seed", None)
            run["_path"] = path
            points.setdefault(tuple(p.items()), []).append(run)
        first, second = list(counts)
        share = counts[first] / (counts[first] + counts[second])
        for key in sorted(points, key=lambda k: [order(v) for _, v in k]):
            runs = points[key]
            try:
                n1 = [float(r[f"n_rest_{first}_mean"]) for r in runs]
                n2 = [float(r[f"n_rest_{second}_mean"]) for r in runs]
            except ValueError:
                sys.exit(f"sorting_purity: {d}: a run at {dict(key)} has an empty or "
                         "non-numeric n_rest_*_mean")
            pur = [x / (x + y) for x, y in zip(n1, n2) if x + y > 0]
            m1, s1 = stat(n1)
            m2, s2 = stat(n2)
            pm, ps = stat(pur) if pur else (float("nan"), float("nan"))
            # No rod of either species at rest: no sorting to speak of.
            sel = ((m1 / counts[first]) / (m2 / counts[second]) if m2 > 0
                   else float("inf") if m1 > 0 else float("nan"))
            pooled = m1 / (m1 + m2) if m1 + m2 > 0 else float("nan")
            row = {"workdir": os.path.basename(os.path.normpath(d))}
            row.update(dict(key))
            row.update({"runs": len(runs), "runs_with_rods_at_rest": len(pur),
                        f"n_rest_{first}": f"{m1:.4g}", f"n_rest_{first}_se": f"{s1:.3g}",
                        f"n_rest_{second}": f"{m2:.4g}", f"n_rest_{second}_se": f"{s2:.3g}",
                        "purity": f"{pm:.4g}", "purity_se": f"{ps:.3g}",
                        "purity_pooled": f"{pooled:.4g}",
                        "mixture_share": f"{share:.4g}", "selectivity": f"{sel:.3g}"})
            row.update(purity_drift(runs, first, second))
            rows.append(row)
    if not rows:
        print("sorting_purity: no runs", file=sys.stderr)
        return 2
    if a.out:
        write_rows(a.out, rows)
    fixed = {"workdir", "runs", "runs_with_rods_at_rest", "purity", "purity_se", "purity_pooled",
             "mixture_share", "selectivity", "purity_drift", "purity_drift_se",
             "purity_drift_within_error"}
    print(f"| workdir | point | runs | {first} at rest (± SE) | {second} at rest (± SE) | "
          f"purity of {first} (± SE over runs) | pooled | {first}'s share of the mixture | selectivity | "
          "purity, last minus middle third (± SE) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        point = ", ".join(f"{k}={v}" for k, v in r.items()
                          if k not in fixed and not k.startswith("n_rest_"))
        runs = (f"{r['runs']}" if r["runs"] == r["runs_with_rods_at_rest"]
                else f"{r['runs']} ({r['runs_with_rods_at_rest']} with rods at rest)")
        print(f"| {r['workdir']} | {point or '-'} | {runs} | "
              f"{fmt(float(r[f'n_rest_{first}']), float(r[f'n_rest_{first}_se']), 1)} | "
              f"{fmt(float(r[f'n_rest_{second}']), float(r[f'n_rest_{second}_se']), 1)} | "
              f"{fmt(float(r['purity']), float(r['purity_se']), 3)} | "
              f"{fmt(float(r['purity_pooled']), float('nan'), 3)} | {r['mixture_share']} | "
              f"{'-' if r['selectivity'] == 'nan' else r['selectivity']} | "
              + (f"{float(r['purity_drift']):+.3f} ± {float(r['purity_drift_se']):.3f}"
                 f"{'' if r['purity_drift_within_error'] == 'true' else ' (beyond error)'}"
                 if "purity_drift" in r else "-") + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
