#!/usr/bin/python3
"""A plug's influx and expulsion against its current size: the flux balance
that decides whether a plug of N rods grows or shrinks. The theory's

    dr/dt = (phi v^2 tau / theta - D_eff theta^alpha) / r

makes d(r^2)/dt, so dN/dt (N ~ theta r^2), the difference of two rates that
do not depend on r: in rods per second, the arrival rate and the escape rate
are each one number at a given angle, and so is their difference. A
critical size r* (plugs below it shrink, above it hold) needs the rates to
depend on N, with the net rate crossing zero upward at N*.

From runs made with output.plug-exchange (arrived_A, escaped_A and held_A in
their time series, --timeseries workdirs of abrods-sweep): each sampling
interval is put in the bin of the plug's size at its start (held_A, the rods
held at the previous sample: the state the interval's arrivals and escapes
come from), and per bin of --bin rods the rates are the interval's counts
pooled over all runs over the time they spent there:

    rate = sum of arrivals (or escapes) / sum of time,   in rods per ks,

with a jackknife standard error over the independent units, --group (each
left out in turn; the samples of one run are correlated). The unit is the
seed unless given (--group seed): the cut plugs of every radius with one
seed start from one source state, so their runs are not independent of each
other; --group run takes each run as one. net = arrived - escaped,
jackknifed as one. The runs pooled must be of one point (the same swept
keys, seed aside; --only picks one) and made with the same flags (each
workdir's flags.txt, its placement file aside), since the rates depend on
the angle, the box and the exchange margin: runs of several radii
(workdirs) of one point are what is pooled. Bins that fewer than --min-runs runs visit are left out (said).
Between neighbouring bins where net changes sign, each with |net| above its
standard error, the crossing is said: upward (net < 0 below, > 0 above) is a
size that divides shrinking from growing plugs, r*'s N; downward is a size
plugs settle to.

  bench/experiments/flux_balance.py docs/data/sweeps/thetac_box8.685_plug_r*_m0.45_19l.d \\
      --only trap.theta=140 [--bin 20] [--min-runs 3] [--out F.csv] [--plot F.png]
"""
import argparse
import csv
import glob
import gzip
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.cli import only_values  # noqa: E402
from abrods.analysis.runs import params_of, point_kept, point_of  # noqa: E402
from abrods.analysis.tables import write_rows  # noqa: E402


HELD, ARRIVED, ESCAPED = "held_A[rods]", "arrived_A[rods]", "escaped_A[rods]"


def run_bins(path, width):
    """Per bin index: [time (s), arrivals, escapes] of one run's series."""
    bins = {}
    with gzip.open(path, "rt") as f:
        reader = csv.DictReader(f)
        missing = [c for c in (HELD, ARRIVED, ESCAPED) if c not in (reader.fieldnames or [])]
        if missing:
            raise ValueError(f"no column {', '.join(missing)}: run with --output.plug-exchange true")
        prev = None
        for r in reader:
            t, held = float(r["time[s]"]), float(r[HELD])
            arrived, escaped = float(r[ARRIVED]), float(r[ESCAPED])
            if prev is not None and arrived >= 0 and escaped >= 0:  # -1: not measured
                b = bins.setdefault(int(prev[1] // width), [0.0, 0.0, 0.0])
                b[0] += t - prev[0]
                b[1] += arrived
                b[2] += escaped
            prev = (t, held)
    return bins


def flags_of(workdir):
    """A workdir's recorded flags (abrods-sweep's flags.txt), its placement file aside; {} if none."""
    path = os.path.join(workdir, "flags.txt")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        pairs = [line.rstrip("\n").split("=", 1) for line in f if "=" in line]
    return {k: v for k, v in pairs if k != "placement-file"}


def jackknife(parts):
    """The pooled ratio sum(x) / sum(t) of (t, x) parts and its jackknife standard error."""
    tt, xx = sum(t for t, _ in parts), sum(x for _, x in parts)
    n = len(parts)
    if n < 2:
        return xx / tt, float("nan")
    loo = [(xx - x) / (tt - t) for t, x in parts if tt - t > 0]
    if len(loo) < n:  # one run holds all the bin's time: no spread to estimate
        return xx / tt, float("nan")
    m = sum(loo) / n
    return xx / tt, math.sqrt((n - 1) / n * sum((r - m) ** 2 for r in loo))


def rows_of(runs, width, min_runs):
    """The table's rows from (group, bins) per run, and the bins left out for too few runs."""
    keys = sorted({k for _, bins in runs for k in bins})
    rows, thin = [], []
    for k in keys:
        here = [(g, bins[k]) for g, bins in runs if k in bins and bins[k][0] > 0]
        if len(here) < min_runs:
            thin.append((k, len(here)))
            continue
        groups = {}  # per jackknife unit: its runs' time and counts summed
        for g, b in here:
            total = groups.setdefault(g, [0.0, 0.0, 0.0])
            for i in range(3):
                total[i] += b[i]
        units = list(groups.values())
        row = {"held_lo": f"{k * width:g}", "held_hi": f"{(k + 1) * width:g}", "runs": len(here),
               "groups": len(units), "time_s": f"{sum(b[1][0] for b in here):.6g}"}
        for name, parts in (("arrived", [(u[0], u[1]) for u in units]),
                            ("escaped", [(u[0], u[2]) for u in units]),
                            ("net", [(u[0], u[1] - u[2]) for u in units])):
            rate, se = jackknife(parts)
            row[f"{name}_per_ks"], row[f"{name}_se"] = f"{1000 * rate:.4g}", f"{1000 * se:.3g}"
        rows.append(row)
    return rows, thin


def crossings(rows):
    """Sign changes of net between neighbouring bins that the errors resolve."""
    out = []
    for lo, hi in zip(rows, rows[1:]):
        if lo["held_hi"] != hi["held_lo"]:
            continue
        a, sa, b, sb = (float(r[c]) for r in (lo, hi) for c in ("net_per_ks", "net_se"))
        if a * b < 0 and abs(a) > sa and abs(b) > sb:
            kind = "upward (shrinking below, growing above)" if a < 0 else "downward (a size plugs settle to)"
            out.append(f"net changes sign {kind} at N = {lo['held_hi']} held rods "
                       f"({a:+.4g} +- {sa:.3g} below, {b:+.4g} +- {sb:.3g} above, rods/ks)")
    return out


def plot(path, rows, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    x = [(float(r["held_lo"]) + float(r["held_hi"])) / 2 for r in rows]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6, 6), sharex=True)
    for name, marker in (("arrived", "o"), ("escaped", "s")):
        top.errorbar(x, [float(r[f"{name}_per_ks"]) for r in rows],
                     yerr=[float(r[f"{name}_se"]) for r in rows], marker=marker, ms=4, lw=1,
                     capsize=2, label=name)
    top.set_ylabel("rods / ks")
    top.legend()
    top.set_title(title)
    bottom.errorbar(x, [float(r["net_per_ks"]) for r in rows], yerr=[float(r["net_se"]) for r in rows],
                    marker="o", ms=4, lw=1, capsize=2, color="k")
    bottom.axhline(0, color="grey", lw=0.8)
    bottom.set_ylabel("net (arrived - escaped), rods / ks")
    bottom.set_xlabel("rods held on the plug at the interval's start (bin centre)")
    fig.tight_layout()
    from abrods.analysis.figures import save_figure
    save_figure(fig, path, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("workdir", nargs="+")
    ap.add_argument("--only", action="append", default=[], metavar="KEY=V1,V2",
                    help="keep the runs with these values (repeatable)")
    ap.add_argument("--bin", type=float, default=20, help="bin width in held rods [20]")
    ap.add_argument("--min-runs", type=int, default=3, help="fewest runs a bin must have [3]")
    ap.add_argument("--group", default="seed",
                    help="the key whose runs form one jackknife unit, or run (each run) [seed]")
    ap.add_argument("--out", help="CSV to write (default: the table on stdout only)")
    ap.add_argument("--plot", metavar="PNG", help="the rates and net against the plug's size")
    a = ap.parse_args()
    tool = "flux_balance"
    if not (a.bin > 0 and math.isfinite(a.bin)):
        sys.exit(f"{tool}: --bin {a.bin}: give a width > 0 rods")
    if a.min_runs < 1:
        sys.exit(f"{tool}: --min-runs {a.min_runs}: give 1 or more")
    only = only_values(a.only, tool)
    runs, points, made = [], set(), None
    for d in a.workdir:
        paths = sorted(glob.glob(os.path.join(d, "*.ts.csv.gz")))
        if not paths:
            sys.exit(f"{tool}: {d}: no time series (*.ts.csv.gz): run the sweep with --timeseries")
        flags = flags_of(d)
        if made is None:
            made = (d, flags)
        elif flags != made[1]:
            keys = sorted(k for k in set(flags) | set(made[1]) if flags.get(k) != made[1].get(k))
            sys.exit(f"{tool}: {d} and {made[0]} were made with other flags ({', '.join(keys)}): "
                     "their rates are not pooled")
        for path in paths:
            point = point_of(path)
            if not point_kept(point, only):
                continue
            points.add(tuple(sorted(point.items())))
            params = params_of(path)
            if a.group != "run" and a.group not in params:
                sys.exit(f"{tool}: {path}: no key {a.group} (--group): give a key of the run's name or run")
            try:
                runs.append((path if a.group == "run" else params[a.group], run_bins(path, a.bin)))
            except ValueError as e:
                sys.exit(f"{tool}: {path}: {e}")
    if not runs:
        sys.exit(f"{tool}: no runs left after --only")
    if len(points) > 1:
        shown = "; ".join(", ".join(f"{k}={v}" for k, v in p) for p in sorted(points))
        sys.exit(f"{tool}: the runs are of {len(points)} points ({shown}): pick one with --only")
    rows, thin = rows_of(runs, a.bin, a.min_runs)
    if not rows:
        sys.exit(f"{tool}: no bin has {a.min_runs} or more runs: give a wider --bin or fewer --min-runs")
    if a.out:
        write_rows(a.out, rows)
    head = ("| held rods | runs | time (s) | arrived (rods/ks, ± SE) | escaped (rods/ks, ± SE) | "
            "net (rods/ks, ± SE) |")
    print(head + "\n|" + " --- |" * 6)
    for r in rows:
        print(f"| {r['held_lo']}–{r['held_hi']} | {r['runs']} ({r['groups']}) | {r['time_s']} | "
              f"{r['arrived_per_ks']} ± {r['arrived_se']} | {r['escaped_per_ks']} ± {r['escaped_se']} | "
              f"{r['net_per_ks']} ± {r['net_se']} |")
    print(f"\n_{len(runs)} runs of {', '.join(f'{k}={v}' for k, v in sorted(points)[0])}; each sampling "
          "interval in the bin of the rods held at its start; runs (jackknife units: "
          f"{'runs' if a.group == 'run' else a.group + 's'}); rates pooled over runs, ± the jackknife "
          "standard error over the units._")
    for k, n in thin:
        print(f"{tool}: bin {k * a.bin:g}-{(k + 1) * a.bin:g} held rods left out: {n} run(s)", file=sys.stderr)
    for line in crossings(rows):
        print(f"{tool}: {line}", file=sys.stderr)
    if a.plot:
        plot(a.plot, rows, ", ".join(f"{k}={v}" for k, v in sorted(points)[0]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
