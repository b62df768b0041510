"""Relaxation fits, window comparisons, overlap tails and sorting purity on hand-made data
whose answers are known."""
import csv
import gzip
import math
import os

import numpy as np
import pytest

from abrods.analysis import compare, overlaps, relaxation, sorting

from conftest import write_run


def test_the_exponential_approach_is_recovered_exactly():
    s = np.linspace(0.0, 1000.0, 501)
    y = relaxation.approach(s, 0.8, 0.5, 150.0)
    eta_inf, b, T, edge = relaxation.fit(s, y)
    assert (eta_inf, b, T) == pytest.approx((0.8, 0.5, 150.0), rel=1e-4)
    assert edge is None
    # A straight line has no plateau in sight: T runs to the grid's top.
    assert relaxation.fit(s, 1e-4 * s)[3] == "high"


def test_a_point_relaxed_long_before_its_end_is_relaxed(tmp_path):
    # Eight seeds of one exponential approach (T = 30 s over 900 s), each with its own offset.
    t = np.arange(1.0, 901.0)
    table = np.array([0.8 + 0.01 * k - 0.5 * np.exp(-t / 30.0) for k in range(-4, 4)])
    import random
    row, fitted = relaxation.analyse(t[t >= 300], table[:, t >= 300], 900.0, 100, random.Random(1), 0.005)
    assert row["verdict"] == "flat"  # nothing left to relax after ten relaxation times
    row, fitted = relaxation.analyse(t, table, 900.0, 100, random.Random(1), 0.005)
    assert row["verdict"] == "relaxed", row
    assert fitted[2] == pytest.approx(30.0, rel=1e-3)


def test_window_means_and_their_z(tmp_path):
    work = str(tmp_path / "w.d")
    for seed, level in ((1, 0.2), (2, 0.4)):
        write_run(work, {"trap.theta": "100"}, seed, [0.0] * 50 + [level] * 50)
    got = compare.runs_of(work, {}, 50, 100, "eta[1]")
    assert got == {(("trap.theta", "100"),): {"1": pytest.approx(0.2), "2": pytest.approx(0.4)}}
    assert compare.runs_of(work, {}, 0, 50, "eta[1]")[(("trap.theta", "100"),)] == {"1": 0.0, "2": 0.0}
    assert compare.z_of(0.2, 0.1) == pytest.approx(2.0)
    assert compare.z_of(0.0, 0.0) == 0.0 and compare.z_of(0.1, 0.0) == math.inf
    assert math.isnan(compare.z_of(0.1, math.nan))


def test_the_overlap_tail_of_known_samples():
    t = overlaps.overlap_tail([0.1, 0.25, 0.35, 0.05], [0.01, 0.03, 0.02, 0.04])
    assert (t.samples, t.worst_mm, t.deeper_than_02, t.deeper_than_03) == (4, 0.35, 0.5, 0.25)
    assert t.median_p90_mm == 0.03  # the upper median of an even count
    with pytest.raises(ValueError):
        overlaps.overlap_tail([], [])


def test_purity_is_the_share_of_rods_at_rest(tmp_path):
    path = str(tmp_path / "trap.theta=90,seed=1.ts.csv.gz")
    with gzip.open(path, "wt", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time[s]", "n_rest_A[rods]", "n_rest_B[rods]"])
        for k in range(1, 91):
            # middle third: A 3, B 1 (purity 0.75); last third: A 9, B 1 (0.9)
            w.writerow([k, 9 if k > 60 else 3, 1])
    mid, last = sorting.window_purity(path, "A", "B")
    assert (mid, last) == (pytest.approx(0.75), pytest.approx(0.9))
    assert sorting.species_of({"n_rest_A_mean": 1, "n_rest_B_mean": 2, "eta_mean": 0}) == ["A", "B"]
    assert sorting.run_params(os.path.join(str(tmp_path), "notes.csv")) is None
