#!/usr/bin/python3
"""The spin of a rod under kick noise with impact friction (kick-persistence =
friction, peak law), simulated as the walk it is, without rods or engine, to
test the diffusive limit of its orientation's D_r that docs/noise-models.md
derives:

    D_r = (5/8) (v0^2 / f) epsilon^6 / epsilon*^4.

At each impact (once per cycle T = 1/f) the spin omega loses up to
epsilon* v0 to friction, never reversing, and gains a kick +-epsilon v0; it is
held between impacts, so the orientation advances by omega T per cycle. D_r is
the slope of the mean-square angle between the run's half and its end (which
leaves out the start and the spin's correlation), with the standard error over
walkers; beside it the limit, their ratio, and, where given, abrods's own
measurement on free rods (docs/data/noise/kick_mapping.csv, friction rows).

  bench/experiments/spin_walk.py [--epsilon 0.3,0.4,0.5,0.7,1.0] [--walkers 20000] [--seed 3]
      [--measured docs/data/noise/kick_mapping.csv]
"""
import argparse
import csv
import math
import sys

import numpy as np

G = 980.665  # cm/s^2


def limit(eps, v0, f, eps_star):
    return 5.0 / 8.0 * v0 ** 2 / f * eps ** 6 / eps_star ** 4


def walk(eps, v0, f, eps_star, walkers, rng):
    """D_r (1/s) and its standard error from `walkers` spins, each run for 40 times the limit's
    persistence 1/D_r (at least 4 s) after 2000 cycles to forget its start."""
    period = 1.0 / f
    cycles = int(max(40.0 / limit(eps, v0, f, eps_star), 4.0) / period)
    omega, angle = np.zeros(walkers), np.zeros(walkers)

    def impact(w):
        return np.sign(w) * np.maximum(np.abs(w) - eps_star * v0, 0.0) + eps * v0 * rng.choice((-1.0, 1.0), walkers)

    for _ in range(2000):
        omega = impact(omega)
    half = None
    for k in range(cycles):
        omega = impact(omega)
        angle += omega * period
        if k == cycles // 2 - 1:
            half = angle.copy()
    slope = (angle ** 2 - half ** 2) / (2.0 * (cycles - cycles // 2) * period)
    return slope.mean(), slope.std(ddof=1) / math.sqrt(walkers)


def measured_rows(path):
    with open(path) as f:
        return {float(r["epsilon_per_cm"]): (float(r["D_r_measured_per_s"]), float(r["D_r_se"]))
                for r in csv.DictReader(f) if r["kick_persistence"] == "friction"}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--epsilon", default="0.3,0.4,0.5,0.7,1.0", help="kick strengths (cm^-1), comma-separated")
    ap.add_argument("--walkers", type=int, default=20000)
    ap.add_argument("--seed", type=int, default=3)
    ap.add_argument("--measured", help="kick_mapping.py's CSV: abrods's D_r beside the walk's")
    # The type-A rod at the paper's drive (docs/noise-models.md).
    ap.add_argument("--drive-frequency", type=float, default=200.0)
    ap.add_argument("--gamma", type=float, default=7.0)
    ap.add_argument("--base-friction", type=float, default=0.03)
    ap.add_argument("--base-restitution", type=float, default=0.1)
    ap.add_argument("--length", type=float, default=0.45)
    a = ap.parse_args()
    try:
        eps_list = [float(x) for x in a.epsilon.split(",")]
    except ValueError:
        sys.exit(f"spin_walk: --epsilon {a.epsilon!r}: give numbers > 0, comma-separated")
    if not eps_list or min(eps_list) <= 0 or a.walkers < 2:
        sys.exit("spin_walk: --epsilon must be > 0 and --walkers >= 2")
    f = a.drive_frequency
    v0 = a.gamma * G / (2.0 * math.pi * f)
    eps_star = 3.0 * a.base_friction * (1.0 + a.base_restitution) / a.length
    measured = measured_rows(a.measured) if a.measured else {}
    rng = np.random.default_rng(a.seed)
    print("| ε (cm⁻¹) | ε / ε* | walk: D_r (s⁻¹) | limit (s⁻¹) | walk / limit |"
          + (" abrods: D_r (s⁻¹) | abrods / limit |" if measured else ""))
    print("|" + " --- |" * (7 if measured else 5))
    for eps in eps_list:
        d, se = walk(eps, v0, f, eps_star, a.walkers, rng)
        lim = limit(eps, v0, f, eps_star)
        row = f"| {eps:g} | {eps / eps_star:.2f} | {d:.4g} ± {se:.2g} | {lim:.4g} | {d / lim:.3f} ± {se / lim:.3f} |"
        if measured:
            m = next((v for k, v in measured.items() if math.isclose(k, eps)), None)
            row += f" {m[0]:.4g} ± {m[1]:.2g} | {m[0] / lim:.3f} ± {m[1] / lim:.3f} |" if m else " - | - |"
        print(row)
    print(f"spin_walk: v0 {v0:.4f} cm/s, f {f:g} Hz, ε* {eps_star:.4f} cm⁻¹, {a.walkers} walkers, seed {a.seed}",
          file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
