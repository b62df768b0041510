#!/usr/bin/python3
"""How much of a plug's exchange with the bulk is flicker across the trap's
edge? output.plug-exchange counts a rod as held from the sample it is at
rest in the trap triangle until its centre leaves the triangle: a held rod
that pokes out of the mouth by a millimetre and back counts as one escape
and one arrival. Here the same count is made with a margin m: a held rod is
let go only when its centre lies farther than m outside the triangle
(m = 0 is the observable's own rule), for several m at once, from one run
per seed sampled as the observable samples (the state every --sample s, rest
as eta's: in the triangle and slower than trap.rest-speed over the
interval). If the rates fall little from m = 0 to m of a rod's length, the
exchange is rods really leaving and joining the plug, not its edge.

The runs are made here through the abrods module (on PYTHONPATH), one per
seed, from the scene KEY=VALUE ... (abrods.Scene keywords) with seed set to
each of --seeds and, with --placement-file PATTERN, placement=file and the
file PATTERN names ({seed} in it replaced):

  PYTHONPATH=build bench/experiments/exchange_margin.py tau=inf kick_persistence=friction \\
      epsilon=0.7 trap_theta=140 box_side=8.685 --seeds 1,2,3,4 \\
      --placement-file 'docs/data/sweeps/plugs_box8.685_r2_19l/theta=140,seed={seed}.csv' \\
      --duration 600 --margins 0,0.1,0.225,0.45,0.9 [--out F.csv]

It prints, per margin, the arrivals and escapes per ks and the rods held at
the end, each the mean over seeds with its standard error.
"""
import argparse
import math
import sys

import numpy as np
import os

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.cli import keyword  # noqa: E402
from abrods.analysis.stats import mean_se as stat  # noqa: E402
from abrods.analysis.tables import write_rows  # noqa: E402
from abrods.analysis.trap import distance_to_triangle, trap_triangle  # noqa: E402


def exchange(sim, duration, sample, margins):
    """Per margin: (arrivals, escapes, held at the end) of one run of duration s."""
    tri = trap_triangle(sim.trap)
    rest = sim.trap["rest_speed"]
    held, counts = {}, {m: [0, 0] for m in margins}
    prev = sim.unwrapped_positions.copy()
    for _ in range(int(round(duration / sample))):
        sim.run(sample)
        pos, up = sim.positions, sim.unwrapped_positions
        speed = np.hypot(*(up - prev).T) / sample
        prev = up.copy()
        outside = np.array([distance_to_triangle(p, tri) for p in pos])  # 0: in the triangle
        at_rest = (outside == 0) & (speed < rest)
        for m in margins:
            if m not in held:  # the first sample: no earlier state to count against
                held[m] = at_rest
                continue
            now = (held[m] & (outside <= m)) | at_rest
            counts[m][0] += int(np.sum(now & ~held[m]))
            counts[m][1] += int(np.sum(held[m] & ~now))
            held[m] = now
    return {m: (counts[m][0], counts[m][1], int(np.sum(held[m]))) for m in margins}


def number_list(text, what):
    try:
        values = [float(x) for x in text.split(",") if x]
    except ValueError:
        values = []
    if not values:
        raise argparse.ArgumentTypeError(f"'{text}': give comma-separated {what}")
    return values


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("keys", nargs="+", type=keyword, metavar="KEY=VALUE", help="the scene")
    ap.add_argument("--seeds", required=True, type=lambda t: number_list(t, "seeds"), help="e.g. 1,2,3,4")
    ap.add_argument("--placement-file", help="a placement per seed, {seed} in the path")
    ap.add_argument("--duration", type=float, default=600.0, help="seconds per run [600]")
    ap.add_argument("--sample", type=float, default=2.0, help="seconds between samples [2]")
    ap.add_argument("--margins", type=lambda t: number_list(t, "margins in cm"), default=[0.0, 0.225, 0.45],
                    help="cm, comma-separated [0,0.225,0.45]")
    ap.add_argument("--out", help="CSV to write")
    a = ap.parse_args()
    if not 0 < a.sample < math.inf or not a.sample * 2 <= a.duration < math.inf:
        sys.exit(f"exchange_margin: --sample {a.sample:g}, --duration {a.duration:g}: give "
                 "0 < sample and a duration of at least two samples")
    if any(not 0 <= m < math.inf for m in a.margins):
        sys.exit("exchange_margin: --margins: give margins >= 0 cm")
    if any(s != int(s) or s < 1 for s in a.seeds):
        sys.exit("exchange_margin: --seeds: give whole numbers >= 1")
    try:
        import abrods
    except ImportError:
        sys.exit("exchange_margin: the abrods module is not on PYTHONPATH (build it; PYTHONPATH=build)")
    runs = []
    for seed in (int(s) for s in a.seeds):
        keys = dict(a.keys, seed=seed, output_sample_every=a.sample)
        if a.placement_file:
            keys.update(placement="file", placement_file=a.placement_file.replace("{seed}", str(seed)))
        try:
            sim = abrods.Simulation(abrods.Scene(**keys))
        except (ValueError, RuntimeError) as e:
            sys.exit(f"exchange_margin: seed {seed}: {e}")
        if not sim.trap:
            sys.exit("exchange_margin: the scene has no trap (give trap_theta)")
        runs.append(exchange(sim, a.duration, a.sample, a.margins))
    rows = []
    print(f"| margin (cm) | runs | arrived (rods/ks, ± SE) | escaped (rods/ks, ± SE) | held at {a.duration:g} s (± SE) |")
    print("| --- | --- | --- | --- | --- |")
    for m in a.margins:
        arr, esc, held = (stat([r[m][k] * (1000 / a.duration if k < 2 else 1) for r in runs]) for k in range(3))
        rows.append({"margin_cm": f"{m:g}", "runs": len(runs), "arrived_per_ks_mean": f"{arr[0]:.4g}",
                     "arrived_per_ks_se": f"{arr[1]:.3g}", "escaped_per_ks_mean": f"{esc[0]:.4g}",
                     "escaped_per_ks_se": f"{esc[1]:.3g}", "held_end_mean": f"{held[0]:.4g}",
                     "held_end_se": f"{held[1]:.3g}"})
        print(f"| {m:g} | {len(runs)} | {arr[0]:.4g} ± {arr[1]:.3g} | {esc[0]:.4g} ± {esc[1]:.3g} | "
              f"{held[0]:.4g} ± {held[1]:.3g} |")
    if a.out:
        write_rows(a.out, rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
