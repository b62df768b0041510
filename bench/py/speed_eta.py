"""Is eta's distribution the same at two steps? Seed by seed from abrods-sweep
workdirs (docs/performance.md, "Speed against c553049"): per setting, eta
averaged over each run's window (the run CSV's eta_mean: t >= 150 s of a 300 s
run, or the last third with --output.average-last), its mean and standard
error over seeds, the runs filled at the end (eta >= 0.1 at the last sample,
plug_events.py's --filled-min) and the overlaps of the time series after the
first 10 s: the worst sample's 90th percentile, the deepest contact, and the
share of samples whose deepest contact is beyond 0.2 mm. Two settings are
compared by Welch's z of the seed means and by the Mann-Whitney U test.

  speed_eta.py [--csv OUT] LABEL=WORKDIR[:KEY=VALUE][+WORKDIR[:KEY=VALUE]] ...

KEY=VALUE keeps the runs whose CSV has that value (e.g. dt=0.04); + pools
workdirs under one label (a seed given twice is refused)."""
import argparse
import csv
import glob
import gzip
import math
import os

from scipy.stats import mannwhitneyu

FILLED_MIN = 0.1


def runs(workdir, key=None, value=None):
    out = []
    for path in sorted(glob.glob(os.path.join(workdir, "*seed=*.csv"))):
        if path.endswith(".ts.csv"):
            continue
        row = next(csv.DictReader(open(path)))
        if key and float(row[key]) != float(value):
            continue
        ts = list(csv.DictReader(gzip.open(path[:-4] + ".ts.csv.gz", "rt")))
        late = [r for r in ts if float(r["time[s]"]) >= 10]
        p90 = [float(r["overlap_p90[mm]"]) for r in late]
        deep = [float(r["overlap_max[mm]"]) for r in late]
        out.append({"seed": int(row["seed"]), "eta": float(row["eta_mean"]),
                    "eta_end": float(ts[-1]["eta[1]"]), "p90_worst": max(p90), "deepest": max(deep),
                    "deep_share": sum(d > 0.2 for d in deep) / len(deep), "wall_s": float(row["wall_s"])})
    return out


def summary(label, rs):
    n = len(rs)
    eta = [r["eta"] for r in rs]
    m = sum(eta) / n
    se = f"{math.sqrt(sum((x - m) ** 2 for x in eta) / (n - 1) / n):.4f}" if n > 1 else "-"
    return {"setting": label, "seeds": n, "eta_mean": f"{m:.4f}", "eta_se": se,
            "filled_at_end": f"{sum(r['eta_end'] >= FILLED_MIN for r in rs)}/{n}",
            "p90_worst_mm": f"{max(r['p90_worst'] for r in rs):.4f}",
            "deepest_mm": f"{max(r['deepest'] for r in rs):.4f}",
            "deep_share": f"{sum(r['deep_share'] for r in rs) / n:.4f}",
            "wall_s_mean": f"{sum(r['wall_s'] for r in rs) / n:.1f}"}


def compare(a, b):
    ea, eb = [r["eta"] for r in a], [r["eta"] for r in b]

    def mse(x):
        m = sum(x) / len(x)
        return m, sum((v - m) ** 2 for v in x) / (len(x) - 1) / len(x)
    (ma, va), (mb, vb) = mse(ea), mse(eb)
    z = (mb - ma) / math.sqrt(va + vb) if va + vb > 0 else float("nan")
    return z, mannwhitneyu(ea, eb, alternative="two-sided").pvalue


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sets", nargs="+", help="LABEL=WORKDIR[:KEY=VALUE]")
    ap.add_argument("--csv", help="write the summary rows here")
    a = ap.parse_args()
    groups = []
    for s in a.sets:
        label, rest = s.split("=", 1)
        rs = []
        for part in rest.split("+"):
            wd, _, sel = part.partition(":")
            k, _, v = sel.partition("=")
            rs += runs(wd, k or None, v or None)
        seeds = [r["seed"] for r in rs]
        if len(set(seeds)) != len(seeds):
            ap.error(f"{label}: a seed is given twice")
        groups.append((label, rs))
    rows = [summary(lab, rs) for lab, rs in groups]
    for row, (lab, rs) in zip(rows[1:], groups[1:]):
        if len(rs) < 2 or len(groups[0][1]) < 2:
            continue
        z, p = compare(groups[0][1], rs)
        row["z_vs_first"], row["mann_whitney_p_vs_first"] = f"{z:.2f}", f"{p:.3f}"
    keys = list(dict.fromkeys(k for r in rows for k in r))
    print("| " + " | ".join(keys) + " |")
    print("|" + " --- |" * len(keys))
    for r in rows:
        print("| " + " | ".join(str(r.get(k, "")) for k in keys) + " |")
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, keys, restval="")
            w.writeheader()
            w.writerows(rows)


if __name__ == "__main__":
    main()
