#!/usr/bin/python3
"""Does a plug's growth depend on its size? The theory's balance

    dr/dt = (phi v^2 tau / theta - D_eff theta^alpha) / r

has both terms go as 1/r, so d(r^2)/dt, and with it the plug's rod count
N ~ theta r^2 (a wedge filled to radius r), changes at a rate that does not
depend on r: at a given angle every plug grows, or every plug shrinks. A
trap that keeps a full plug but does not fill from empty (bistable, the box
family from both sides) breaks that, and plugs of several sizes, cut from a
full one by plug_start.py --radius, say where: the rate dN/dt against the
starting N.

For each run of each WORKDIR (abrods-sweep --timeseries workdirs) the rods
in the trap N(t) (n_trap_A, whatever their speed: the plug and its brim)
over [0, --window] seconds (900 unless given): N0 its first sample, the
rate its least-squares slope, N_end its mean over the window's last fifth.
Per point (the run's swept keys, seed left out) and plug radius: the mean
and standard error over seeds of each, how many runs grew (N_end > N0), how
many kept at least half their rods (N_end >= N0 / 2: a plug that held, where
one that dissolves falls to the empty trap's few rods)
and how many ended with the trap empty (N_end below --empty rods, 5 unless
given: a few rods pass through an empty trap). Runs made with
output.trap-flux also give the plug's two fluxes apart: the rods that became
(joined) and stopped being (released) at rest in the trap over the window,
per ks, the influx onto the plug and its expulsion, each of which the
theory's form also makes the same for every size (rods whose speed flickers
about the rest speed count in both, so only their difference is the net
growth of the plug). Runs made with output.plug-exchange give them without
that flicker: the rods that arrived on the plug (became held: at rest in
the trap since they entered it) and that escaped it (held rods that left the
trap) per ks; these columns are shown when a run has them. --radius WORKDIR=CM names
each workdir's plug radius (0 for runs from an empty trap, inf for a whole
plug); a workdir without one is refused. A run shorter than the window is
refused: its rate would be over another span.

  bench/experiments/plug_growth.py D1.d D2.d ... --radius D1.d=0 --radius D2.d=1.5 \\
      [--window 900] [--out F.csv]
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
from abrods.analysis.runs import point_kept, point_of  # noqa: E402
from abrods.analysis.stats import mean_se as stat  # noqa: E402
from abrods.analysis.tables import write_rows  # noqa: E402


COLUMN = "n_trap_A[rods]"
# Per sample, the rods that (output.trap-flux) became and stopped being at rest in the trap, and
# (output.plug-exchange) arrived on and escaped from the plug: a name each, and its column.
FLUXES = (("joined", "joined_A[rods]"), ("released", "released_A[rods]"),
          ("arrived", "arrived_A[rods]"), ("escaped", "escaped_A[rods]"))
FIELDS = ("plug_radius_cm", "runs", "n0_mean", "n0_se", "rate_per_ks_mean", "rate_per_ks_se",
          "n_end_mean", "n_end_se", "grew", "kept_half", "emptied", "window_s") + tuple(
              f"{name}_per_ks_{s}" for name, _ in FLUXES for s in ("mean", "se"))


def slope(samples):
    """The least-squares slope of (t, y) samples."""
    n = len(samples)
    tm = sum(t for t, _ in samples) / n
    ym = sum(y for _, y in samples) / n
    stt = sum((t - tm) ** 2 for t, _ in samples)
    return sum((t - tm) * (y - ym) for t, y in samples) / stt


def series(path):
    """A run's (time, N) samples and, per flux of FLUXES its series has, that flux's (time,
    rods) samples, in one read of its series."""
    with gzip.open(path, "rt") as f:
        reader = csv.DictReader(f)
        have = [(name, c) for name, c in FLUXES if c in (reader.fieldnames or [])]
        samples, fluxes = [], {name: [] for name, _ in have}
        for r in reader:
            t = float(r["time[s]"])
            samples.append((t, float(r[COLUMN])))
            for name, c in have:
                fluxes[name].append((t, float(r[c])))
    return samples, fluxes


def run_flux(samples, window):
    """A flux's rods per s over [0, window] (samples not measured, -1, left out)."""
    return sum(n for t, n in samples if t <= window * (1 + 1e-9) and n >= 0) / window


def run_growth(samples, window):
    """N0, dN/dt (rods per s) and N_end of one run's series over [0, window]."""
    if not samples or samples[-1][0] < window * (1 - 1e-9):
        end = samples[-1][0] if samples else 0
        raise ValueError(f"the run ends at {end:g} s, before the window's {window:g} s")
    inside = [(t, y) for t, y in samples if t <= window * (1 + 1e-9)]
    if len(inside) < 3:
        raise ValueError(f"{len(inside)} samples in the window: give a longer --window")
    tail = [y for t, y in inside if t >= 0.8 * window]
    return inside[0][1], slope(inside), sum(tail) / len(tail)


def point_rows(workdir, radius, a, curves):
    """The rows of a workdir's points; each point's runs' series go into curves."""
    runs = {}
    paths = sorted(glob.glob(os.path.join(workdir, "*.ts.csv.gz")))
    if not paths:
        raise ValueError(f"{workdir}: no time series (*.ts.csv.gz): run the sweep with --timeseries")
    for path in paths:
        point = point_of(path)
        if not point_kept(point, a.only):
            continue
        if a.by:
            missing = [k for k in a.by if k not in point]
            if missing:
                raise ValueError(f"{path}: no key {', '.join(missing)} (--by)")
            point = {k: point[k] for k in a.by}
        samples, fluxes = series(path)
        try:
            g = run_growth(samples, a.window)
        except ValueError as e:
            raise ValueError(f"{path}: {e}") from None
        key = tuple(sorted(point.items()))
        runs.setdefault(key, []).append((g, {n: run_flux(f, a.window) for n, f in fluxes.items()}))
        curves.setdefault((key, radius), []).append(samples)
    rows = []
    for key, runs_here in sorted(runs.items()):
        row = dict(key)
        gs = [g for g, _ in runs_here]
        n0, rate, end = (stat([g[i] for g in gs]) for i in range(3))
        row.update({"plug_radius_cm": f"{radius:g}", "runs": len(gs), "n0_mean": f"{n0[0]:.4g}",
                    "n0_se": f"{n0[1]:.3g}", "rate_per_ks_mean": f"{1000 * rate[0]:.4g}",
                    "rate_per_ks_se": f"{1000 * rate[1]:.3g}", "n_end_mean": f"{end[0]:.4g}",
                    "n_end_se": f"{end[1]:.3g}",
                    "grew": sum(g[2] > g[0] for g in gs), "kept_half": sum(g[2] >= g[0] / 2 for g in gs),
                    "emptied": sum(g[2] < a.empty for g in gs),
                    "window_s": f"{a.window:g}"})
        for name, _ in FLUXES:  # a point's flux when every one of its runs has it
            if all(name in f for _, f in runs_here):
                m, se = stat([f[name] for _, f in runs_here])
                row.update({f"{name}_per_ks_mean": f"{1000 * m:.4g}", f"{name}_per_ks_se": f"{1000 * se:.3g}"})
        rows.append(row)
    return rows


def plot(path, curves, window):
    """The seeds' mean N(t) over the window, one panel per point, one line per radius."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    points = sorted({k for k, _ in curves}, key=lambda k: [float(v) for _, v in k])
    fig, axes = plt.subplots(1, len(points), figsize=(4.5 * len(points), 4), squeeze=False, sharey=True)
    for ax, key in zip(axes[0], points):
        for (k, radius), series in sorted(curves.items(), key=lambda c: c[0][1]):
            if k != key:
                continue
            grid = [t for t, _ in series[0] if t <= window * (1 + 1e-9)]
            byt = [dict(s) for s in series]
            mean = [sum(d.get(t, float("nan")) for d in byt) / len(byt) for t in grid]
            ax.plot(grid, mean, lw=1, label=f"r = {radius:g} cm ({len(series)} runs)")
        ax.set_title(", ".join(f"{k} = {v}" for k, v in key))
        ax.set_xlabel("t [s]")
        ax.legend(fontsize=7)
    axes[0][0].set_ylabel("rods in the trap, seeds' mean")
    fig.tight_layout()
    from abrods.analysis.figures import save_figure
    save_figure(fig, path, dpi=110)


def radius_value(text):
    workdir, sep, value = text.rpartition("=")
    try:
        r = float(value)
    except ValueError:
        r = float("nan")
    if not sep or not workdir or not r >= 0:
        raise argparse.ArgumentTypeError(f"'{text}': give WORKDIR=CM with CM >= 0 (inf for a whole plug)")
    return os.path.normpath(workdir), r


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("workdir", nargs="+")
    ap.add_argument("--radius", action="append", type=radius_value, default=[], metavar="WORKDIR=CM",
                    help="the plug radius of a workdir's runs (0: from empty; inf: a whole plug)")
    ap.add_argument("--window", type=float, default=900.0, help="seconds from the start [900]")
    ap.add_argument("--empty", type=float, default=5.0, help="rods below which a trap ends empty [5]")
    ap.add_argument("--only", action="append", default=[], metavar="KEY=V1,V2",
                    help="keep only the points with these values (repeatable)")
    ap.add_argument("--by", help="comma-separated keys that make a point [all swept keys]")
    ap.add_argument("--out", help="CSV to write")
    ap.add_argument("--plot", metavar="PNG", help="the seeds' mean N(t) per point and radius")
    a = ap.parse_args()
    a.only = only_values(a.only, "plug_growth")
    a.by = [k for k in (a.by or "").split(",") if k]
    if not 0 < a.window < math.inf:
        sys.exit(f"plug_growth: --window {a.window}: give a window > 0 s")
    if not 0 <= a.empty < math.inf:
        sys.exit(f"plug_growth: --empty {a.empty}: give a count >= 0")
    radii = dict(a.radius)
    rows, curves = [], {}
    for w in a.workdir:
        w = os.path.normpath(w)
        if w not in radii:
            sys.exit(f"plug_growth: {w}: no --radius {w}=CM given")
        try:
            rows += point_rows(w, radii[w], a, curves)
        except ValueError as e:
            sys.exit(f"plug_growth: {e}")
    if not rows:
        sys.exit("plug_growth: no run of the workdirs has the points --only asks for")
    keys = sorted({k for r in rows for k in r} - set(FIELDS))
    rows.sort(key=lambda r: tuple((k not in r, float(r.get(k, 0))) for k in keys) + (float(r["plug_radius_cm"]),))
    if a.out:
        write_rows(a.out, rows)
    # joined and released always (a '-' without them), arrived and escaped where a run has them.
    shown = [n for n, _ in FLUXES[:2]] + [n for n, _ in FLUXES[2:] if any(f"{n}_per_ks_mean" in r for r in rows)]
    print("| point | plug radius (cm) | runs | N0 (± SE) | dN/dt (rods/ks, ± SE) | N_end (± SE) | grew | "
          "kept half | ended empty | " + "".join(f"{n} (rods/ks, ± SE) | " for n in shown).rstrip())
    print("| --- " * (9 + len(shown)) + "|")

    def pm(r, k):
        return f"{r[k + '_mean']} ± {r[k + '_se']}" if k + "_mean" in r else "-"
    for r in rows:
        point = ", ".join(f"{k}={r[k]}" for k in keys if k in r)
        print(f"| {point} | {r['plug_radius_cm']} | {r['runs']} | {pm(r, 'n0')} | {pm(r, 'rate_per_ks')} | "
              f"{pm(r, 'n_end')} | {r['grew']}/{r['runs']} | {r['kept_half']}/{r['runs']} | "
              f"{r['emptied']}/{r['runs']} | "
              + "".join(f"{pm(r, n + '_per_ks')} | " for n in shown).rstrip())
    print(f"\n_N: rods in the trap; rate: least-squares slope over 0–{a.window:g} s; N_end: mean over "
          f"its last fifth; kept half: N_end >= N0 / 2; ended empty: N_end < {a.empty:g}; joined, released: "
          f"rods that became and "
          f"stopped being at rest in the trap over the window, per ks (runs with output.trap-flux; "
          f"'-' without)" + ("; arrived, escaped: rods that came to rest on the plug and held rods that "
                             "left the trap, per ks (output.plug-exchange)" if len(shown) > 2 else "")
          + "; ± the standard error over seeds._")
    if a.plot:
        plot(a.plot, curves, a.window)
    return 0


if __name__ == "__main__":
    sys.exit(main())
