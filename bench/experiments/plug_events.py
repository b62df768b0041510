#!/usr/bin/python3
"""Fills and escapes of the trap, run by run: the all-or-nothing reading of
the time series that abrods-sweep --timeseries keeps (NAME.ts.csv.gz).

A run's trap counts as *filled* at a sample when eta >= --filled-min (0.1 by
default, as abrods-thetac's), *empty* when eta < --empty-max (0.02). An
*escape* is a filled stretch followed by an empty one, a *fill* the reverse;
samples in between change nothing (hysteresis, so that a plug losing a few
rods is not counted). Per run: eta at the end, filled at the end, fills,
escapes, the fraction of the last third and of the last two thirds (after
a first third of transient) spent filled, the rods inside the trap
(at rest or not) at each escape, and the last time eta changed by more than
--rods rods' worth (a frozen plug stops changing; a run whose trap is filled
and has not changed for --frozen seconds at its end counts as frozen; a quiet
stretch before an escape may include time spent between --empty-max and
--filled-min, while the frozen exposure counts only runs filled at the end:
the bound on frozen plugs' escape rate errs on the safe side). Per
workdir and parameter point (seeds pooled): runs filled at the end out of
all, with a 95 % Wilson interval, and the escapes per filled hour.

The time spent filled is the kinetic reading of all-or-nothing trapping: a
trap that fills and empties again and again is filled for the fraction of
time set by its fill and escape rates, which a run's end state samples only
once. abrods-thetac reads the per-run CSV with
--eta-column filled_fraction_last_two_thirds: theta_c is then where the trap
is filled half the time, with a bootstrap over seeds.

--label DIR=NAME names a workdir NAME in the tables, and workdirs of one NAME are pooled per
point (a sweep's extra seeds kept in a workdir of their own; a seed in two of them is
refused). --fisher A,B compares two workdirs (or labels) point by point: runs filled at the
end in each, and Fisher's exact test of the two counts (two-sided: the probability, with the
margins fixed, of tables no more likely than the one seen).

  bench/experiments/plug_events.py docs/data/sweeps/conv_default.d --out docs/data/sweeps/conv_default_events.csv
"""
import argparse
import glob
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.cli import only_values, workdir_labels  # noqa: E402
from abrods.analysis.events import series_events  # noqa: E402
from abrods.analysis.runs import params_of, point_kept, point_of, value_order as order  # noqa: E402
from abrods.analysis.stats import fisher_exact, mean_se as stat, wilson  # noqa: E402
from abrods.analysis.tables import markdown, write_rows  # noqa: E402


def frozen_hours(row, frozen):
    """How long a run's plug was watched after it had been quiet for `frozen`
    seconds, at the run's end (hours)."""
    if row["filled_end"] != "true":
        return 0.0
    return max(0.0, float(row["duration_s"]) - float(row["last_change_s"]) - frozen) / 3600


def late_escapes(row, frozen):
    """Escapes of a run that came after a quiet stretch of `frozen` seconds."""
    return sum(float(q) >= frozen for q in row["quiet_before_escapes_s"].split(";") if q)


def print_fisher(groups, names):
    """Per point that both workdirs hold: each one's runs filled at the end and Fisher's p."""
    by = {}
    for key, g, point in in_order(groups):
        by.setdefault(point, {})[key[0]] = sum(r["filled_end"] == "true" for r in g), len(g)
    common = [pt for pt, d in by.items() if all(n in d for n in names)]
    if not common:
        sys.exit(f"plug_events: --fisher: no point is in both {names[0]} and {names[1]}")
    lines = []
    for pt in common:
        (k1, n1), (k2, n2) = by[pt][names[0]], by[pt][names[1]]
        lines.append([pt, f"{k1}/{n1}", f"{k2}/{n2}", f"{fisher_exact(k1, n1, k2, n2):.3g}"])
    print(markdown(["point", f"{names[0]}: filled at end", f"{names[1]}: filled at end",
                    "Fisher's exact p (two-sided)"], lines), end="")
    return 0


def in_order(groups):
    """Each point's key, its runs and its name ("k=v, ..."), by workdir and then by the
    values of its keys."""
    for key in sorted(groups, key=lambda k: (k[0], [order(v) for _, v in k[1:]])):
        yield key, groups[key], ", ".join(f"{k_}={v}" for k_, v in key[1:])


def quantiles(values):
    """min / median (the upper one of an even count) / max as text, or '-'."""
    if not values:
        return "-"
    v = sorted(values)
    return f"{v[0]:.2f} / {v[len(v) // 2]:.2f} / {v[-1]:.2f}"


def print_peaks(groups):
    """How big plugs grew before they left, against the plugs that stayed
    (frozen at the end): if the plugs that left were all smaller than those
    that stayed, the trap is emptied while a plug forms, not once it has."""
    print("| workdir | point | escapes | eta at its peak before each escape (min / median / max) | "
          "runs frozen at the end | their eta at the end (min / median / max) | "
          "frozen plugs larger than the largest that left |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for key, g, point in in_order(groups):
        peaks = [float(q) for r in g for q in r["peak_eta_before_escapes"].split(";") if q]
        frozen = [float(r["eta_end"]) for r in g if r["frozen_end"] == "true"]
        # With no escape at a point there is no plug that left to compare with.
        above = f"{sum(f > max(peaks) for f in frozen)}/{len(frozen)}" if frozen and peaks else "-"
        print(f"| {key[0]} | {point} | {len(peaks)} | {quantiles(peaks)} | {len(frozen)}/{len(g)} | "
              f"{quantiles(frozen)} | {above} |")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("workdir", nargs="+")
    ap.add_argument("--filled-min", type=float, default=0.1)
    ap.add_argument("--empty-max", type=float, default=0.02)
    ap.add_argument("--rods", type=float, default=3.0,
                    help="a change of eta by this many rods counts as a change")
    ap.add_argument("--frozen", type=float, default=300.0,
                    help="a filled trap unchanged for this long at the end is frozen [300 s]")
    ap.add_argument("--out", help="per-run CSV to write (default: none)")
    ap.add_argument("--peaks", action="store_true",
                    help="print, per point, how big plugs grew before they left against the "
                         "plugs frozen at the end, instead of the events table")
    ap.add_argument("--only", action="append", default=[], metavar="KEY=V1,V2",
                    help="only points with these values (repeatable)")
    ap.add_argument("--label", action="append", default=[], metavar="DIR=NAME",
                    help="call workdir DIR (its base name) NAME; one NAME pools its workdirs")
    ap.add_argument("--fisher", metavar="A,B",
                    help="Fisher's exact test of the filled counts of workdirs (or labels) A and B")
    a = ap.parse_args()
    only = only_values(a.only, "plug_events")
    labels = workdir_labels(a.label, "plug_events")
    fisher = a.fisher.split(",") if a.fisher else None
    if fisher is not None and (len(fisher) != 2 or not all(fisher)):
        sys.exit(f"plug_events: --fisher {a.fisher!r}: give two workdirs or labels, A,B")
    rows, points = [], []  # per run: its row, and its parameter point (seeds pooled)
    for d in a.workdir:
        files = [f for f in sorted(glob.glob(os.path.join(d, "*.ts.csv.gz"))) if point_kept(point_of(f), only)]
        if not files:  # a sweep not started yet: said, and left out
            print(f"plug_events: {d}: no *.ts.csv.gz yet (abrods-sweep --timeseries writes them)",
                  file=sys.stderr)
            continue
        for path in files:
            e = series_events(path, filled_min=a.filled_min, empty_max=a.empty_max,
                              rods=a.rods, frozen=a.frozen)
            p = params_of(path)
            name = os.path.basename(os.path.normpath(d))
            row = {"workdir": labels.get(name, name), **p,
                   "duration_s": f"{e.duration:g}", "eta_end": f"{e.eta_end:.4g}",
                   "filled_end": str(e.filled_end).lower(), "fills": e.fills,
                   "escapes": e.escapes,
                   "filled_fraction_last_third": f"{e.filled_fraction_last_third:.3g}",
                   "filled_fraction_last_two_thirds": f"{e.filled_fraction_last_two_thirds:.3g}",
                   "filled_s": f"{e.filled_s:g}",
                   "last_change_s": f"{e.last_change_s:g}",
                   "frozen_end": str(e.frozen_end).lower(),
                   "in_trap_at_escapes": ";".join(f"{n:g}" for n in e.in_trap_at_escapes),
                   "quiet_before_escapes_s": ";".join(f"{q:g}" for q in e.quiet_before_escapes_s),
                   "peak_eta_before_escapes": ";".join(f"{q:.3g}" for q in e.peak_eta_before_escapes),
                   "eta_max": f"{e.eta_max:.4g}"}
            rows.append(row)
            points.append((row["workdir"],) + tuple((k, v) for k, v in p.items() if k != "seed"))
    if not rows:
        print("plug_events: no runs", file=sys.stderr)
        return 2
    # Are frozen plugs absorbing? Escapes that came after a quiet stretch of
    # --frozen or more, against the time plugs spent frozen beyond that at the
    # end of runs (a lower bound of the exposure: quiet stretches that ended
    # in a change are not counted); with none, a 95 % upper bound of 3/exposure.
    quiet = [float(q) for r in rows for q in r["quiet_before_escapes_s"].split(";") if q]
    late = sum(q >= a.frozen for q in quiet)
    exposure = sum(frozen_hours(r, a.frozen) for r in rows)
    bound = f", rate < {3 / exposure:.2g} per hour (95 %)" if late == 0 and exposure > 0 else ""
    left = sorted(float(n) for r in rows for n in r["in_trap_at_escapes"].split(";") if n)
    if left:
        print(f"plug_events: {len(left)} escapes; rods inside the trap (at rest or not) as eta fell "
              f"below {a.empty_max:g}: fewest {left[0]:g}, median {left[len(left) // 2]:g}, most "
              f"{left[-1]:g}; {sum(n >= 10 for n in left)} of {len(left)} with 10 or more",
              file=sys.stderr)
    print(f"plug_events: {late} of {len(quiet)} escapes came after a quiet stretch of "
          f"{a.frozen:g} s or more (longest {max(quiet, default=0):g} s); plugs frozen at the end "
          f"were watched {exposure:.2g} h beyond {a.frozen:g} s quiet{bound}", file=sys.stderr)
    if a.out:
        write_rows(a.out, rows)
    # Per point, seeds pooled.
    groups = {}
    for point, r in zip(points, rows):
        if any(q["seed"] == r["seed"] for q in groups.get(point, [])):
            sys.exit(f"plug_events: {r['workdir']}: seed {r['seed']} at "
                     f"{', '.join(f'{k}={v}' for k, v in point[1:])} is in two pooled workdirs")
        groups.setdefault(point, []).append(r)
    if fisher is not None:
        return print_fisher(groups, fisher)
    if a.peaks:
        return print_peaks(groups)
    print("| workdir | point | runs | filled at end (95 % Wilson) | fills | escapes | "
          "escapes per filled hour | time filled, last two thirds (± SE over seeds) | "
          "frozen at end | escapes after frozen / frozen hours | last change (s, per run) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for key, g, point in in_order(groups):
        k = sum(r["filled_end"] == "true" for r in g)
        lo, hi = wilson(k, len(g), 0.95)  # groups are never empty
        hours = sum(float(r["filled_s"]) for r in g) / 3600
        esc = sum(r["escapes"] for r in g)
        rate = f"{esc / hours:.2g}" if hours > 0 else "-"
        ff_mean, ff_se = stat([float(r["filled_fraction_last_two_thirds"]) for r in g])
        print(f"| {key[0]} | {point} | {len(g)} | {k}/{len(g)} [{lo:.2f}, {hi:.2f}] | "
              f"{sum(r['fills'] for r in g)} | {esc} | {rate} | {ff_mean:.3f} ± {ff_se:.3f} | "
              f"{sum(r['frozen_end'] == 'true' for r in g)}/{len(g)} | "
              f"{sum(late_escapes(r, a.frozen) for r in g)} / "
              f"{sum(frozen_hours(r, a.frozen) for r in g):.2g} | "
              f"{', '.join(r['last_change_s'] for r in g)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
