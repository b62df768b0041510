#!/usr/bin/python3
"""Is a jammed plug absorbing, and can noise expel it? (issue 12, step 4:
which mechanism empties the trap in the model.)

For each seed: the paper's box with a trap of each --theta and persistent rods
(tau 20 s) runs --fill-time seconds; the plug it holds then is taken as it
is (positions and angles) into fresh runs of --watch seconds that differ
only in the rotational noise (--taus, --epsilons, and a new noise seed), and each is
followed: eta at the start and end, its smallest value, whether the trap
emptied (filled at the start, eta >= 0.1, and below 0.02 at some sample;
samples of the first --settle seconds are skipped, as a fresh run counts no
rod at rest at first), and, for rods that stayed within 0.5 mm
of where they were (the plug), the rms change of their orientation, against
sqrt(2 t / tau) for a free rod. Writes one row per seed and noise.

  PYTHONPATH=build /usr/bin/python3 bench/experiments/frozen_plug.py --out docs/data/sweeps/frozen_plug.csv
"""
import argparse
import math
import sys

import numpy as np

import abrods
import os

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.tables import write_rows  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--theta", type=float, nargs="+", default=[140.0, 120.0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--fill-time", type=float, default=600.0)
    ap.add_argument("--watch", type=float, default=300.0)
    ap.add_argument("--taus", type=float, nargs="*", default=[20.0, 2.0, 0.5, 0.16],
                    help="white rotational noise of the watched runs: persistence times (s)")
    ap.add_argument("--epsilons", type=float, nargs="*", default=[],
                    help="and/or kick noise with impact friction (tau inf, kick-persistence "
                         "friction): kick strengths (cm^-1)")
    ap.add_argument("--settle", type=float, default=10.0,
                    help="samples before this time of a watched run are skipped [10 s]")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    rows = []
    for theta, seed in [(t, s) for t in a.theta for s in a.seeds]:
        fill = abrods.Simulation(abrods.Scene(trap_theta=theta, tau=20, seed=seed,
                                              output_sample_every=2, output_report=False))
        fill.run(a.fill_time)
        eta = np.asarray(fill.eta)
        per_rod = next((e / n for e, n in zip(fill.eta, fill.n_rest_A) if n > 0), float("nan"))
        last = eta[len(eta) // 2:]
        quiet = bool(np.all(np.abs(last - last[-1]) <= 3 * per_rod))
        pos0, ang0 = fill.positions, np.array(fill.angles)
        noises = [("tau", tau, {"tau": tau}) for tau in a.taus]
        noises += [("epsilon", e, {"tau": "inf", "kick_persistence": "friction", "epsilon": e})
                   for e in a.epsilons]
        for kind, value, keys in noises:
            sim = abrods.Simulation(abrods.Scene(trap_theta=theta, seed=1000 + seed,
                                                 output_sample_every=2, output_report=False,
                                                 **keys))
            sim.positions = pos0
            sim.angles = ang0
            start = sim.unwrapped_positions
            sim.run(a.watch)
            # A rod counts as at rest only after a while at rest: the first
            # samples of a fresh run read 0 however full the trap is.
            t = np.asarray(sim.timeseries["time"])
            e = np.asarray(sim.eta)[t >= a.settle]
            moved = np.linalg.norm(sim.unwrapped_positions - start, axis=1)
            held = moved < 0.05
            dang = np.asarray(sim.angles) - ang0
            rms = float(np.sqrt(np.mean(dang[held] ** 2))) if held.any() else float("nan")
            rows.append({"trap.theta": f"{theta:g}", "seed": seed, "fill_s": f"{a.fill_time:g}",
                         "eta_filled": f"{eta[-1]:.4g}", "quiet_second_half": str(quiet).lower(),
                         "tau": f"{value:g}" if kind == "tau" else "inf",
                         "epsilon": f"{value:g}" if kind == "epsilon" else "",
                         "watch_s": f"{a.watch:g}", "eta_start": f"{e[0]:.4g}",
                         "eta_end": f"{e[-1]:.4g}", "eta_min": f"{e.min():.4g}",
                         "emptied": str(bool(e[0] >= 0.1 and e.min() < 0.02)).lower(),
                         "rods_held": int(held.sum()), "rms_turn_held_rad": f"{rms:.3g}",
                         "free_rod_rms_turn_rad": (f"{math.sqrt(2 * a.watch / value):.3g}"
                                                   if kind == "tau" else "")})
            print(rows[-1], file=sys.stderr)
    write_rows(a.out, rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
