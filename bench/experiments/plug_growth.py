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
and standard error over seeds of each, and how many runs grew (N_end > N0)
and how many ended with the trap empty (N_end below --empty rods, 5 unless
given: a few rods pass through an empty trap). --radius WORKDIR=CM names
each workdir's plug radius (0 for runs from an empty trap, inf for a whole
plug); a workdir without one is refused. A run shorter than the window is
refused: its rate would be over another span.

  bench/experiments/plug_growth.py D1.d D2.d ... --radius D1.d=0 --radius D2.d=1.5 \\
      [--window 900] [--out F.csv]
"""
import argparse
import glob
import math
import os
import sys

from csv_out import write_rows
from stationarity import point_of, series_of
from summarize_points import stat

COLUMN = "n_trap_A[rods]"
FIELDS = ("plug_radius_cm", "runs", "n0_mean", "n0_se", "rate_per_ks_mean", "rate_per_ks_se",
          "n_end_mean", "n_end_se", "grew", "emptied", "window_s")


def slope(samples):
    """The least-squares slope of (t, y) samples."""
    n = len(samples)
    tm = sum(t for t, _ in samples) / n
    ym = sum(y for _, y in samples) / n
    stt = sum((t - tm) ** 2 for t, _ in samples)
    return sum((t - tm) * (y - ym) for t, y in samples) / stt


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


def point_rows(workdir, radius, window, empty):
    runs = {}
    for path in sorted(glob.glob(os.path.join(workdir, "*.ts.csv.gz"))):
        point = point_of(path)
        try:
            g = run_growth(series_of(path, COLUMN), window)
        except ValueError as e:
            raise ValueError(f"{path}: {e}") from None
        runs.setdefault(tuple(sorted(point.items())), []).append(g)
    if not runs:
        raise ValueError(f"{workdir}: no time series (*.ts.csv.gz): run the sweep with --timeseries")
    rows = []
    for key, gs in sorted(runs.items()):
        row = dict(key)
        n0, rate, end = (stat([g[i] for g in gs]) for i in range(3))
        row.update({"plug_radius_cm": f"{radius:g}", "runs": len(gs), "n0_mean": f"{n0[0]:.4g}",
                    "n0_se": f"{n0[1]:.3g}", "rate_per_ks_mean": f"{1000 * rate[0]:.4g}",
                    "rate_per_ks_se": f"{1000 * rate[1]:.3g}", "n_end_mean": f"{end[0]:.4g}",
                    "n_end_se": f"{end[1]:.3g}",
                    "grew": sum(g[2] > g[0] for g in gs), "emptied": sum(g[2] < empty for g in gs),
                    "window_s": f"{window:g}"})
        rows.append(row)
    return rows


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
    ap.add_argument("--out", help="CSV to write [stdout]")
    a = ap.parse_args()
    if not 0 < a.window < math.inf:
        sys.exit(f"plug_growth: --window {a.window}: give a window > 0 s")
    if not 0 <= a.empty < math.inf:
        sys.exit(f"plug_growth: --empty {a.empty}: give a count >= 0")
    radii = dict(a.radius)
    rows = []
    for w in a.workdir:
        w = os.path.normpath(w)
        if w not in radii:
            sys.exit(f"plug_growth: {w}: no --radius {w}=CM given")
        try:
            rows += point_rows(w, radii[w], a.window, a.empty)
        except ValueError as e:
            sys.exit(f"plug_growth: {e}")
    keys = sorted({k for r in rows for k in r} - set(FIELDS))
    rows.sort(key=lambda r: tuple(float(r.get(k, "nan")) for k in keys) + (float(r["plug_radius_cm"]),))
    write_rows(a.out, rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
