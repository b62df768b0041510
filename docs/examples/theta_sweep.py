#!/usr/bin/python3
"""eta(theta) from Python: a small sweep of the trap's opening angle in the
paper's periodic box (models/periodic-19.3l.ini, persistent rods, tau 20 s),
each run's eta averaged over its second half, mean and spread over seeds.

    PYTHONPATH=build /usr/bin/python3 docs/examples/theta_sweep.py \\
        --duration 150 --seeds 2 --out docs/figures/python_eta_theta.png

(the committed figure; the suite runs it with --duration 10 --seeds 1).
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import abrods  # noqa: E402


def eta_of(theta, seed, duration):
    sim = abrods.Simulation(abrods.Scene(trap_theta=theta, seed=seed, duration=duration))
    sim.run(duration)
    late = sim.timeseries["time"] >= duration / 2
    return sim.eta[late].mean()


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--angles", default="40,60,80,100,120,140", help="degrees [%(default)s]")
    ap.add_argument("--duration", type=float, default=150.0, help="s per run [%(default)s]")
    ap.add_argument("--seeds", type=int, default=2, help="seeds per angle [%(default)s]")
    ap.add_argument("--out", default="python_eta_theta.png", help="figure [%(default)s]")
    a = ap.parse_args()
    angles = [float(x) for x in a.angles.split(",")]
    eta = np.array([[eta_of(t, s, a.duration) for s in range(1, a.seeds + 1)] for t in angles])
    for t, e in zip(angles, eta):
        print(f"theta {t:5.1f} deg: eta {e.mean():.3f} (seeds: {', '.join(f'{x:.3f}' for x in e)})")
    fig, ax = plt.subplots(figsize=(4.5, 3.2), dpi=120)
    ax.errorbar(angles, eta.mean(axis=1), yerr=eta.std(axis=1) if a.seeds > 1 else None,
                marker="o", capsize=3)
    ax.set_xlabel("trap opening angle θ (deg)")
    ax.set_ylabel("η (mean over the second half)")
    ax.set_title(f"abrods from Python: {a.seeds} seed(s), {a.duration:g} s per run", fontsize=9)
    ax.set_ylim(bottom=0)
    fig.tight_layout()
    fig.savefig(a.out)


if __name__ == "__main__":
    main()
