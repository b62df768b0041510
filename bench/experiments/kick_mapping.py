#!/usr/bin/python3
"""D_r(epsilon) of the kick noise, measured on free rods (no contacts, v = 0,
no other noise) through the Python module: the orientation's mean-square
displacement between t1 and t2, D_r = (MSD(t2) - MSD(t1)) / (2 (t2 - t1)),
its standard error from the rods' spread, for held kicks (kick-persistence =
cycle, whose mapping is epsilon^2 v0^2 / (2 f)) and for impact friction
(kick-persistence = friction, no closed form above its threshold epsilon* =
3 mu_b (1 + e_b) / l = 0.22 /cm). Writes docs/data/noise/kick_mapping.csv.

  PYTHONPATH=build /usr/bin/python3 bench/experiments/kick_mapping.py
"""
import argparse
import math
import os

import abrods
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.tables import write_rows  # noqa: E402

EPSILONS = [0.05, 0.1, 0.15, 0.2, 0.22, 0.25, 0.3, 0.4, 0.5, 0.6, 0.7, 0.75, 0.8, 0.9, 1.0, 1.5, 2.0]


def measure(eps, mode, rods, t1, t2, seed):
    sim = abrods.Simulation(abrods.Scene(trap_enabled=False, box_side=20, count=rods, tau="inf",
                                         v=0, contact_rods_collide=False, epsilon=eps,
                                         kick_persistence=mode, dt=0.01, seed=seed))
    a0 = sim.angles.copy()
    sim.run(t1)
    d1 = sim.angles - a0
    sim.run(t2 - t1)
    d2 = sim.angles - a0
    per_rod = (d2 ** 2 - d1 ** 2) / (2 * (t2 - t1))
    return per_rod.mean(), per_rod.std(ddof=1) / math.sqrt(len(per_rod))


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rods", type=int, default=2000)
    ap.add_argument("--t1", type=float, default=10.0)
    ap.add_argument("--t2", type=float, default=30.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default=os.path.join("docs", "data", "noise", "kick_mapping.csv"))
    a = ap.parse_args()
    f, v0 = 200.0, 7 * 980.665 / (2 * math.pi * 200.0)
    rows = []
    for eps in EPSILONS:
        for mode in ("cycle", "friction"):
            d, se = measure(eps, mode, a.rods, a.t1, a.t2, a.seed)
            held = eps ** 2 * v0 ** 2 / (2 * f)
            rows.append({"epsilon_per_cm": eps, "kick_persistence": mode,
                         "D_r_measured_per_s": f"{d:.6g}", "D_r_se": f"{se:.3g}",
                         "D_r_held_mapping_per_s": f"{held:.6g}",
                         "tau_s": f"{1 / d:.6g}" if d > 0 else "inf"})
            print(f"epsilon {eps:5.2f} /cm  {mode:8s}  D_r = {d:.4g} +- {se:.2g} /s"
                  f"  (held mapping {held:.4g})  tau = {1 / d:.4g} s")
    write_rows(a.out, rows)


if __name__ == "__main__":
    main()
