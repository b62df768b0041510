"""The thetac readings, plug events and stationarity against hand-made sweeps whose answers are
known; the end-state reading against the committed runs the issue of its mislabelling cites."""
import glob
import math
import os

import pytest

from abrods.analysis import events, runs as R, stationarity, sweep, thetac

from conftest import ROOT


def test_a_runs_name_is_read_back_as_its_parameters():
    params = {"trap.theta": "120", "tau": "inf"}
    name = R.run_name(params, 3)
    assert name == "trap.theta=120,tau=inf,seed=3"
    for suffix in (R.SUMMARY, R.SERIES, R.CHECKPOINT, R.END_CHECKPOINT, R.INPUTS):
        assert R.params_of("/w/" + name + suffix) == {**params, "seed": "3"}
    assert R.point_of(name + R.SERIES) == params
    with pytest.raises(ValueError):
        R.params_of("sweep.csv")


def test_a_workdir_lists_runs_only(tmp_path, step_sweep):
    (tmp_path / "step.d" / "tmpabc.csv").write_text("run\n")
    (tmp_path / "step.d" / "flags.txt").write_text("tau=inf\n")
    assert len(R.run_summaries(step_sweep)) == 48
    assert all(R.is_run_file(f) for f in R.run_summaries(step_sweep))
    assert not R.is_run_file(str(tmp_path / "step.d" / "notes.csv"))
    assert len(R.run_series(step_sweep)) == 48


def test_the_end_state_reading_counts_runs_that_end_filled(step_sweep):
    table = sweep.events(step_sweep)
    ended = {float(t): list(g["filled_end"]) for t, g in table.groupby("trap.theta")}
    r = thetac.end_filled_reading(ended)
    assert [r.counts[t][0] for t in sorted(r.counts)] == [8, 8, 7, 6, 0, 0]
    # 6/8 at 130 deg and 0/8 at 135: half at 130 + 5 (0.75 - 0.5) / 0.75.
    assert r.thetac == pytest.approx(130 + 5 / 3, abs=1e-9)
    assert r.lo < r.thetac < r.hi


def test_the_last_third_mean_is_another_count(step_sweep):
    # What the mislabelled reading counted: runs whose last-third mean eta exceeds 0.1.
    table = sweep.summaries(step_sweep)
    above = {float(t): int((g["eta_mean"] > 0.1).sum()) for t, g in table.groupby("trap.theta")}
    assert [above[t] for t in sorted(above)] == [8, 8, 7, 3, 0, 0]


def test_the_committed_8100_s_runs_end_filled_8_8_7_6_0_0():
    workdir = os.path.join(ROOT, "docs", "data", "sweeps", "thetac_eps0.7_8100s_19l.d")
    if not glob.glob(os.path.join(workdir, "*.ts.csv.gz")):
        pytest.skip("the committed runs are not in this tree")
    table = sweep.events(workdir)
    ended = {float(t): list(g["filled_end"]) for t, g in table.groupby("trap.theta")}
    r = thetac.end_filled_reading(ended)
    assert [r.counts[t] for t in sorted(r.counts)] == [(8, 8), (8, 8), (7, 8), (6, 8), (0, 8), (0, 8)]
    assert r.thetac == pytest.approx(131.667, abs=1e-3)


def test_the_plateau_reading_finds_a_known_step_and_covers_the_grid():
    # eta 0.8 up to 120 deg, 0 from 140 (a 20 deg grid): the mean crosses halfway at 130.
    curve = {float(t): ([0.8 + 0.01 * s for s in range(-4, 4)] if t <= 120 else [0.0] * 8)
             for t in range(60, 180, 20)}
    r = thetac.plateau_reading(curve, n_resamples=200)
    assert r.thetac == pytest.approx(130.0, abs=0.5)
    # Every seed's value is far from halfway: the seeds alone pin the crossing tightly, but the
    # step lies anywhere between 120 and 140 deg.
    assert r.seeds_hi - r.seeds_lo < 2.0
    assert (r.lo, r.hi) == (120.0, 140.0)
    assert r.seeds == 8


def test_no_contrast_means_no_plateau_reading():
    r = thetac.plateau_reading({100.0: [0.01, 0.02], 120.0: [0.0, 0.01]})
    assert r.thetac is None and r.lo is None


def test_the_time_filled_reading_is_the_plateau_reading_of_the_time_filled():
    curve = {100.0: [1.0, 1.0], 110.0: [0.75, 0.75], 120.0: [0.0, 0.0]}
    r = thetac.time_filled_reading(curve, n_resamples=0)
    assert r.thetac == pytest.approx(110 + 10 * 0.25 / 0.75)


def test_plug_events_count_fills_and_escapes_with_hysteresis():
    x = [0.0, 0.2, 0.05, 0.2, 0.01, 0.0, 0.15, 0.15]
    fills, escapes, filled, left, peaks = events.events(x, [float(k) for k in range(len(x))])
    # 0.05 lies between empty (< 0.02) and filled (>= 0.1): no escape there.
    assert (fills, escapes) == (2, 1)
    assert filled == [False, True, True, True, False, False, True, True]
    assert left == [4.0] and peaks == [0.2]
    t = [float(k + 1) for k in range(len(x))]
    e = events.run_events(t, x, [math.nan] * len(x), [math.nan] * len(x))
    assert e.filled_end and e.eta_end == 0.15
    assert e.filled_fraction_last_two_thirds == pytest.approx(4 / 6)  # t = 3..8


def test_a_drifting_run_is_not_stationary_and_a_flat_one_is():
    t = [float(k + 1) for k in range(300)]
    flat = [0.5 + 0.01 * ((-1) ** k) for k in range(300)]
    drift = [0.001 * k + 0.01 * ((-1) ** k) for k in range(300)]
    assert stationarity.run_stationarity(t, flat).stationary()
    assert not stationarity.run_stationarity(t, drift).stationary()
    m, se = stationarity.batch_mean_se([1.0, 1.0, 3.0, 3.0], 2)
    assert (m, se) == (2.0, 1.0)


def test_the_seeds_pooled_difference_is_the_mean_of_the_paired_differences():
    runs = [stationarity.RunStationarity(9, 0.5, 0.01, 0.5 + d, 0.01, 0.0) for d in (0.1, 0.2, 0.3)]
    p = stationarity.point_stationarity(runs)
    assert p.diff_mean == pytest.approx(0.2)
    assert p.diff_se == pytest.approx(0.1 / math.sqrt(3))
    assert p.z == pytest.approx(0.2 / (0.1 / math.sqrt(3)))
    assert p.verdict() == "false"


def test_a_merged_sweeps_row_finds_its_runs_series(tmp_path, step_sweep):
    # step_sweep is tmp_path/step.d: its merged CSV is tmp_path/step.csv.
    summary = R.summary_path(step_sweep, {"epsilon": "0.7", "trap.theta": "130"}, 5)
    row = R.read_summary(summary)
    assert R.series_of_row(summary, row) == R.sibling(summary, R.SERIES)
    merged = str(tmp_path / "step.csv")
    assert R.series_of_row(merged, row) == R.sibling(summary, R.SERIES)
    assert R.series_of_row(str(tmp_path / "other.csv"), row) is None
    assert events.series_events(R.series_of_row(merged, row)).filled_end
