"""Hand-made sweeps: workdirs of runs written as abrods-sweep keeps them, whose answers are known."""
import csv
import gzip
import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
if not any(os.path.isfile(os.path.join(p, "abrods", "analysis", "__init__.py")) for p in sys.path):
    sys.path.insert(0, os.path.join(ROOT, "build"))


def write_run(workdir, params, seed, eta, dt=1.0, extra=None):
    """One run: its summary (eta_mean over the last third) and its time series eta(t)."""
    from abrods.analysis import runs as R
    os.makedirs(workdir, exist_ok=True)
    summary = R.summary_path(workdir, params, seed)
    t = [dt * (k + 1) for k in range(len(eta))]
    last = [x for ti, x in zip(t, eta) if ti > 2 * t[-1] / 3]
    row = {"run": 0, **params, "seed": seed, "eta_mean": sum(last) / len(last),
           "time_s": t[-1], "wall_s": 1.0, "binary_sha256": "0123456789abcdef", **(extra or {})}
    with open(summary, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(row))
        w.writeheader()
        w.writerow(row)
    with gzip.open(R.sibling(summary, R.SERIES), "wt", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time[s]", "eta[1]", "n_trap_A[rods]", "n_rest_A[rods]"])
        for ti, x in zip(t, eta):
            w.writerow([ti, x, round(x * 100), round(x * 100)])
    return summary


@pytest.fixture
def step_sweep(tmp_path):
    """A sweep whose runs end filled 8, 8, 7, 6, 0, 0 times of 8 at 115-140 deg (the counts of
    the committed 8100 s runs at epsilon = 0.7), and whose last-third means give other counts:
    at 130 deg three of the six runs that end filled were empty for most of their last third."""
    workdir = str(tmp_path / "step.d")
    filled = {115: 8, 120: 8, 125: 7, 130: 6, 135: 0, 140: 0}
    for theta, k in filled.items():
        for seed in range(1, 9):
            if seed > k:
                eta = [0.3] * 20 + [0.0] * 40  # filled early, empty at the end
            elif theta == 130 and seed > 3:
                eta = [0.0] * 57 + [0.5] * 3  # filled only in the last three samples
            else:
                eta = [0.0] * 10 + [0.8] * 50
            write_run(workdir, {"epsilon": "0.7", "trap.theta": str(theta)}, seed, eta)
    return workdir
