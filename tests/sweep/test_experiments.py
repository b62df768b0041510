#!/usr/bin/python3
"""The readings of the sweeps' time series that docs/experiments/ quotes
(bench/experiments/plug_events.py and stationarity.py), on synthetic series
whose fills, escapes, plug sizes, quiet stretches and drifts are known."""
import csv
import gzip
import math
import os
import random
import statistics
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXP = os.path.join(ROOT, "bench", "experiments")
sys.path.insert(0, EXP)
sys.path.insert(0, os.path.join(ROOT, "build"))  # abrods.analysis, as the build lays it out

from abrods.analysis import events as plug_events  # noqa: E402
from abrods.analysis import stats  # noqa: E402
from abrods.analysis import noise  # noqa: E402
from abrods.analysis import runs, stationarity  # noqa: E402

PER_ROD = 0.005  # eta of one rod at rest


def write_series(workdir, name, t, eta):
    """A time series as abrods-sweep --timeseries keeps it (rods = eta / PER_ROD)."""
    os.makedirs(workdir, exist_ok=True)
    with gzip.open(os.path.join(workdir, name + ".ts.csv.gz"), "wt", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time[s]", "eta[1]", "n_trap_A[rods]", "n_rest_A[rods]"])
        for ti, xi in zip(t, eta):
            rods = round(xi / PER_ROD)
            w.writerow([ti, xi, rods + 5, rods])


def script(name, *args):
    return subprocess.run([sys.executable, os.path.join(EXP, name), *args],
                          capture_output=True, text=True)


def assert_refused(test, message, name, *args):
    """The script exits non-zero and says `message` on stderr."""
    p = script(name, *args)
    test.assertNotEqual(p.returncode, 0)
    test.assertIn(message, p.stderr)


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


class PlugEvents(unittest.TestCase):
    def test_fills_escapes_and_peaks_with_hysteresis(self):
        # Fill to 0.3, drop to 0.05 (between the thresholds: no event), back
        # to 0.4, escape; fill to 0.6 and stay.
        x = [0.0, 0.3, 0.05, 0.4, 0.01, 0.0, 0.2, 0.6, 0.6]
        fills, escapes, filled, left, peaks = plug_events.events(x, [0] * len(x), 0.1, 0.02)
        self.assertEqual((fills, escapes), (2, 1))
        self.assertEqual(peaks, [0.4])  # the spell's highest eta, across the dip
        self.assertEqual(filled, [False, True, True, True, False, False, True, True, True])

    def test_a_slow_drain_is_change_not_quiet(self):
        # One rod's worth every sample: never 2.5 rods from its neighbour,
        # but always moving away from where it last changed.
        x = [0.5 - k * PER_ROD for k in range(40)]
        changes = plug_events.changed_samples(x, 2.5 * PER_ROD)
        self.assertEqual([k for k, c in enumerate(changes) if c], list(range(3, 40, 3)))

    def test_per_run_and_per_point_readings(self):
        with tempfile.TemporaryDirectory() as d:
            work = os.path.join(d, "w.d")
            t = list(range(0, 901, 2))
            # Seed 1: fills at 100 s to 0.25, escapes at 200 s, fills again at
            # 300 s to 0.5 and freezes there. Seed 2: never fills.
            one = [0.0 if ti < 100 else 0.25 if ti < 200 else 0.0 if ti < 300 else 0.5 for ti in t]
            write_series(work, "trap.theta=140,tau=20,seed=1", t, one)
            write_series(work, "trap.theta=140,tau=20,seed=2", t, [0.0] * len(t))
            # At 100 deg a plug that fills and never leaves: nothing left to compare with.
            write_series(work, "trap.theta=100,tau=20,seed=1", t, [0.0 if ti < 50 else 0.8 for ti in t])
            out = os.path.join(d, "events.csv")
            p = script("plug_events.py", work, "--out", out)
            self.assertEqual(p.returncode, 0, p.stderr)
            r0, r1, r2 = read(out)  # sorted by file name: 100 before 140
            self.assertEqual((r1["fills"], r1["escapes"], r1["filled_end"]), ("2", "1", "true"))
            self.assertEqual(r1["last_change_s"], "300")
            self.assertEqual(r1["frozen_end"], "true")  # 600 s unchanged at the end
            self.assertEqual(r1["peak_eta_before_escapes"], "0.25")
            self.assertEqual(float(r1["quiet_before_escapes_s"]), 98)  # 102..200 s held still
            self.assertEqual(r1["in_trap_at_escapes"], "5")  # the 5 non-resting rods of the series
            # Filled from 300 s on: the whole last third; 600 of the last 600 s.
            self.assertEqual(float(r1["filled_fraction_last_third"]), 1.0)
            self.assertEqual(r2["fills"], "0")
            self.assertEqual(r2["filled_end"], "false")
            self.assertIn("| w.d | trap.theta=140, tau=20 | 2 | 1/2 ", p.stdout)
            p = script("plug_events.py", work, "--peaks")
            self.assertEqual(p.returncode, 0, p.stderr)
            # One escape from a plug of 0.25; one frozen plug of 0.5, larger.
            self.assertIn("| w.d | trap.theta=140, tau=20 | 1 | 0.25 / 0.25 / 0.25 | 1/2 | "
                          "0.50 / 0.50 / 0.50 | 1/1 |", p.stdout)
            self.assertIn("| w.d | trap.theta=100, tau=20 | 0 | - | 1/1 | 0.80 / 0.80 / 0.80 | - |",
                          p.stdout)


    def test_labels_pool_extra_seeds_and_fisher_compares_counts(self):
        with tempfile.TemporaryDirectory() as d:
            t = list(range(0, 301, 2))
            full, empty = [0.0 if ti < 50 else 0.5 for ti in t], [0.0] * len(t)
            # Setting a: seeds 1-2 in one workdir, 3-4 in another (its extra seeds), all filled.
            # Setting b: 4 seeds, one filled.
            for work, seeds, filled in (("a.d", (1, 2), (1, 2)), ("a_more.d", (3, 4), (3, 4)),
                                        ("b.d", (1, 2, 3, 4), (1,))):
                for seed in seeds:
                    write_series(os.path.join(d, work), f"trap.theta=130,seed={seed}", t,
                                 full if seed in filled else empty)
            dirs = [os.path.join(d, w) for w in ("a.d", "a_more.d", "b.d")]
            pooled = ["--label", "a.d=a", "--label", "a_more.d=a", "--label", "b.d=b"]
            p = script("plug_events.py", *dirs, *pooled)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("| a | trap.theta=130 | 4 | 4/4 ", p.stdout)
            self.assertIn("| b | trap.theta=130 | 4 | 1/4 ", p.stdout)
            # 4/4 against 1/4: p = 2 x C(4,4) C(4,1) / C(8,5) = 8/56 (the two tables as extreme).
            p = script("plug_events.py", *dirs, *pooled, "--fisher", "a,b")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("| trap.theta=130 | 4/4 | 1/4 | 0.143 |", p.stdout)
            self.assertAlmostEqual(stats.fisher_exact(6, 8, 3, 8), 0.31469, places=4)
            self.assertEqual(stats.fisher_exact(3, 8, 3, 8), 1.0)
            # The same seed in two pooled workdirs is one run counted twice: refused.
            assert_refused(self, "seed 1 at trap.theta=130 is in two pooled workdirs", "plug_events.py",
                           dirs[0], dirs[2], "--label", "a.d=x", "--label", "b.d=x")
            assert_refused(self, "--label 'a.d': give DIR=NAME", "plug_events.py", dirs[0], "--label", "a.d")
            assert_refused(self, "--fisher 'a': give two workdirs or labels", "plug_events.py", dirs[0],
                           "--fisher", "a")
            assert_refused(self, "--fisher: no point is in both a.d and c", "plug_events.py", dirs[0],
                           "--fisher", "a.d,c")


class OverlapTails(unittest.TestCase):
    def test_worst_sample_and_tail_fractions(self):
        with tempfile.TemporaryDirectory() as d:
            work = os.path.join(d, "w.d")
            os.makedirs(work)
            for seed, deep in ((1, 0.25), (2, 0.35)):
                with gzip.open(os.path.join(work, f"epsilon=0.7,trap.theta=100,seed={seed}.ts.csv.gz"),
                               "wt", newline="") as f:
                    w = csv.writer(f)
                    w.writerow(["time[s]", "eta[1]", "overlap_p90[mm]", "overlap_max[mm]"])
                    # 10 samples after 50 s, one of them deep; a deeper one before
                    # 50 s is the placement's and left out.
                    w.writerow([10, 0, 0.5, 0.9])
                    for k in range(10):
                        w.writerow([60 + k, 0, 0.01 * (k + 1), deep if k == 3 else 0.05])
            p = script("overlap_tails.py", work, "--by", "epsilon")
            self.assertEqual(p.returncode, 0, p.stderr)
            # 20 samples: worst 0.35; 2 deeper than 0.2 mm, 1 deeper than 0.3 mm; the
            # median of the p90s (0.01 ... 0.10, twice) is the upper middle one, 0.06.
            self.assertIn("| w.d | epsilon=0.7 | 2 | 20 | 0.350 | 0.100 | 0.0500 | 0.0600 |", p.stdout)
            # Up to 62 s: 3 samples per run (60, 61, 62 s), the deep ones (63 s) after.
            p = script("overlap_tails.py", work, "--by", "epsilon", "--until", "62")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("| w.d | epsilon=0.7 | 2 | 6 | 0.050 | 0.000 | 0.0000 | 0.0200 |", p.stdout)

    def test_samples_with_a_plug_and_bands_of_eta(self):
        with tempfile.TemporaryDirectory() as d:
            work = os.path.join(d, "w.d")
            os.makedirs(work)
            for theta in (60, 100):
                with gzip.open(os.path.join(work, f"trap.theta={theta},seed=1.ts.csv.gz"), "wt",
                               newline="") as f:
                    w = csv.writer(f)
                    w.writerow(["time[s]", "eta[1]", "overlap_p90[mm]", "overlap_max[mm]"])
                    # eta 0.05 (shallow) for 4 samples, then 0.85 (deep at 60 deg) for 4.
                    for k in range(8):
                        full = k >= 4
                        w.writerow([60 + k, 0.85 if full else 0.05, 0.02,
                                    0.25 if full and theta == 60 else 0.05])
            p = script("overlap_tails.py", work, "--eta-above", "0.2", "--only", "trap.theta=60")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("| w.d | trap.theta=60 | 1 | 4 | 0.250 | 1.000 | 0.0000 | 0.0200 |", p.stdout)
            self.assertNotIn("trap.theta=100", p.stdout)
            p = script("overlap_tails.py", work, "--by-eta", "0.1")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("| w.d | eta 0.00-0.10 | 2 | 8 | 0.050 | 0.000 |", p.stdout)
            self.assertIn("| w.d | eta 0.80-0.90 | 2 | 8 | 0.250 | 0.500 |", p.stdout)
            assert_refused(self, "--by-eta 0.0: give a band width", "overlap_tails.py", work,
                           "--by-eta", "0")
            assert_refused(self, "give KEY=V1,V2", "overlap_tails.py", work, "--only", "theta")


class ComparePoints(unittest.TestCase):
    def test_window_means_compared_point_by_point(self):
        with tempfile.TemporaryDirectory() as d:
            a, b = os.path.join(d, "a.d"), os.path.join(d, "b.d")
            t = list(range(0, 1801, 2))
            for seed in (1, 2, 3):
                # a: runs of 1800 s, 0.4 up to 900 s and 0.9 after: over (600, 900] it
                # reads 0.4 whatever came later. b: 900 s runs at 0.4 (100 deg) and 0.7 (120).
                for work, theta, series in ((a, 100, [0.4 if ti <= 900 else 0.9 for ti in t]),
                                            (a, 120, [0.4] * len(t)),
                                            (b, 100, [0.4] * 451), (b, 120, [0.7] * 451)):
                    name = f"trap.theta={theta},seed={seed}"
                    write_series(work, name, t[:len(series)],
                                 [x + 0.01 * seed for x in series])
                    open(os.path.join(work, name + ".csv"), "w").close()  # finished
            p = script("compare_points.py", a, b, "--window", "600", "900")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("| trap.theta=100 | 0.420 ± 0.006 (3) | 0.420 ± 0.006 (3) | +0.000 | yes", p.stdout)
            self.assertIn("| trap.theta=120 | 0.420 ± 0.006 (3) | 0.720 ± 0.006 (3) | +0.300 | no", p.stdout)
            # One sweep early against late, run by run: a's rise after 900 s.
            p = script("compare_points.py", a, a, "--window", "600", "900", "--other-window",
                       "1000", "1800")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("| trap.theta=100 | 0.420 ± 0.006 (3) | 0.920 ± 0.006 (3) | +0.500 | no", p.stdout)
            # Two sweeps of other lengths, each over its own window: b's 900 s runs are
            # not dropped for having no samples in a's later window.
            p = script("compare_points.py", a, b, "--window", "1000", "1800", "--other-window",
                       "600", "900")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("| trap.theta=100 | 0.920 ± 0.006 (3) | 0.420 ± 0.006 (3) | -0.500 | no", p.stdout)
            # --same-seeds reads a sweep continued as another while it is under way: over the
            # seeds both have finished (2 of a's 3), not a's 3 against e's 2.
            e = os.path.join(d, "e.d")
            for seed in (1, 2):
                name = f"trap.theta=100,seed={seed}"
                write_series(e, name, t[:451], [0.4 + 0.01 * seed] * 451)
                open(os.path.join(e, name + ".csv"), "w").close()
            p = script("compare_points.py", a, e, "--window", "600", "900")
            self.assertIn("| trap.theta=100 | 0.420 ± 0.006 (3) | 0.415 ± 0.005 (2) |", p.stdout)
            p = script("compare_points.py", a, e, "--window", "600", "900", "--same-seeds")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("| trap.theta=100 | 0.415 ± 0.005 (2) | 0.415 ± 0.005 (2) | +0.000 | yes", p.stdout)
            self.assertNotIn("trap.theta=120", p.stdout)
            # --paired: a rise of ~0.06 shared by seeds that differ by 0.1 from one another is
            # within the combined errors, and far outside the seed-by-seed differences' error.
            f = os.path.join(d, "f.d")
            for seed in (1, 2, 3):
                name = f"trap.theta=100,seed={seed}"
                write_series(f, name, t, [0.3 + 0.1 * seed + (0.05 + 0.002 * seed ** 2 if ti > 900 else 0)
                                          for ti in t])
                open(os.path.join(f, name + ".csv"), "w").close()
            late = ("--window", "600", "900", "--other-window", "1000", "1800")
            p = script("compare_points.py", f, f, *late)
            self.assertIn("| +0.059 | yes (0.7) |", p.stdout)
            p = script("compare_points.py", f, f, *late, "--paired")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("| difference, seed by seed (± SE) |", p.stdout)
            self.assertIn("| 0.500 ± 0.058 (3) | 0.559 ± 0.062 (3) | +0.059 ± 0.005 | no (12.7) |", p.stdout)
            # A continuation's shared start differs by exactly 0 in every seed: it agrees.
            p = script("compare_points.py", a, e, "--window", "600", "900", "--paired")
            self.assertIn("| trap.theta=100 | 0.415 ± 0.005 (2) | 0.415 ± 0.005 (2) | +0.000 ± 0.000 | yes (0.0) |",
                          p.stdout)
            # --only keeps the points asked for, and refuses what is not KEY=V1,V2 (the
            # check stationarity.only_values shares with relaxation.py and overlap_tails.py).
            p = script("compare_points.py", a, b, "--window", "600", "900", "--only", "trap.theta=120,130")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("| trap.theta=120 |", p.stdout)
            self.assertNotIn("| trap.theta=100 |", p.stdout)
            # A key one sweep names in its grid and the other does not: left out with --ignore,
            # and refused when the sweep holding it has two values of it (its points pooled).
            c = os.path.join(d, "c.d")
            for side in ("8.685", "12.285"):
                for seed in (1, 2):
                    name = f"trap.theta=100,box.side={side},seed={seed}"
                    write_series(c, name, t[:451], [0.4 + 0.01 * seed] * 451)
                    open(os.path.join(c, name + ".csv"), "w").close()
                if side == "8.685":
                    p = script("compare_points.py", b, c, "--window", "600", "900", "--ignore", "box.side")
                    self.assertEqual(p.returncode, 0, p.stderr)
                    self.assertIn("| trap.theta=100 | 0.420 ± 0.006 (3) | 0.415 ± 0.005 (2) | -0.005 | yes", p.stdout)
            assert_refused(self, "--ignore box.side: " + c + " has 2 values of it (8.685, 12.285)",
                           "compare_points.py", b, c, "--window", "600", "900", "--ignore", "box.side")
            # plug_events.py and stationarity.py keep the same points (fill_tables.py reads a sweep
            # grown by a value without it until the value's runs are collected whole).
            p = script("plug_events.py", a, "--only", "trap.theta=120")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("| a.d | trap.theta=120 | 3 |", p.stdout)
            self.assertNotIn("trap.theta=100", p.stdout)
            p = script("stationarity.py", a, "--only", "trap.theta=120", "--out", os.path.join(d, "s.csv"))
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual([r["trap.theta"] for r in read(os.path.join(d, "s.csv"))], ["120"] * 3)
            assert_refused(self, "stationarity: no runs", "stationarity.py", a, "--only", "trap.theta=140")
            for bad in ("trap.theta", "trap.theta=", "=120", "trap.theta=120,"):
                for tool, args in (("compare_points.py", (a, b, "--window", "600", "900")),
                                   ("relaxation.py", (a,)), ("plug_events.py", (a,)),
                                   ("stationarity.py", (a,))):
                    assert_refused(self, f"{tool[:-3]}: --only {bad!r}: give KEY=V1,V2", tool,
                                   *args, "--only", bad)


class Stationarity(unittest.TestCase):
    def test_a_drift_shared_by_the_seeds_is_found_and_flat_runs_pass(self):
        with tempfile.TemporaryDirectory() as d:
            work = os.path.join(d, "w.d")
            t = list(range(0, 901, 2))
            for seed, level in ((1, 0.50), (2, 0.55), (3, 0.60), (4, 0.65)):
                # Point A: flat (with a seed-dependent level); point B: rising
                # by 0.1 per 300 s, the same in every seed.
                write_series(work, f"trap.theta=100,seed={seed}", t, [level] * len(t))
                write_series(work, f"trap.theta=120,seed={seed}", t,
                             [level + 0.1 * ti / 300 + 0.002 * seed * (ti % 4 == 0) for ti in t])
            points = os.path.join(d, "points.csv")
            p = script("stationarity.py", work, "--out", os.path.join(d, "runs.csv"),
                       "--by-point", points)
            self.assertEqual(p.returncode, 0, p.stderr)
            rows = {r["trap.theta"]: r for r in read(points)}
            self.assertEqual(rows["100"]["stationary"], "true")
            self.assertEqual(float(rows["100"]["diff_mean"]), 0.0)
            self.assertEqual(rows["120"]["stationary"], "false")
            # Middle-third and last-third means of a ramp differ by one third of 0.3.
            self.assertAlmostEqual(float(rows["120"]["diff_mean"]), 0.1, places=2)
            self.assertEqual(rows["120"]["drift_within_error"], "false")

    def test_batch_means_error_of_a_constant_is_zero(self):
        m, se = stationarity.batch_mean_se([0.3] * 50, 5)
        self.assertAlmostEqual(m, 0.3)
        self.assertEqual(se, 0.0)


class Relaxation(unittest.TestCase):
    """Exponential approaches with known eta_inf and T, seeds scattered about
    them (fixed offsets) plus sample noise, read back within fixed bounds and
    within the bootstrap's errors; and the verdicts of the cases that are not
    approaches."""

    OFFSETS = (-0.035, -0.025, -0.015, -0.005, 0.005, 0.015, 0.025, 0.035)

    def write_point(self, work, theta, end, curve, offset_scale, sample_sd, seeds=8, step=2):
        rng = random.Random(theta)
        t = list(range(0, end + 1, step))
        for seed in range(1, seeds + 1):
            shift = offset_scale * self.OFFSETS[seed - 1]
            name = f"trap.theta={theta},seed={seed}"
            write_series(work, name, t, [curve(ti) + shift + rng.gauss(0, sample_sd) for ti in t])
            open(os.path.join(work, name + ".csv"), "w").close()  # finished

    def run_on(self, work, *args):
        out = os.path.join(os.path.dirname(work), "relax.csv")
        p = script("relaxation.py", work, "--out", out, "--bootstrap", "100", *args)
        self.assertEqual(p.returncode, 0, p.stderr)
        return {r["trap.theta"]: r for r in read(out)}, p

    def test_relaxation_time_and_plateau_recovered(self):
        with tempfile.TemporaryDirectory() as d:
            work = os.path.join(d, "w.d")
            # 100 deg: T = 400 s, runs of 2700 s (6.75 T): relaxed (the last third 0.003
            # below eta_inf, within its error). 120 deg: T = 900 s, runs of 1800 s
            # (2 T): the last third is still 0.11 below eta_inf. 125 deg: a falling
            # approach (a plug melting), T = 300 s over 2700 s.
            self.write_point(work, 100, 2700, lambda t: 0.7 - 0.6 * math.exp(-t / 400), 1, 0.01)
            self.write_point(work, 120, 1800, lambda t: 0.7 - 0.6 * math.exp(-t / 900), 0.3, 0.01)
            self.write_point(work, 125, 2700, lambda t: 0.2 + 0.6 * math.exp(-t / 300), 0.3, 0.01)
            self.write_point(work, 130, 1800, lambda t: 0.1 + 0.4 * t / 1800, 0.3, 0.01)
            self.write_point(work, 140, 1800, lambda t: 0.003, 0.01, 0.001)
            png = os.path.join(d, "relax.png")
            rows, _ = self.run_on(work, "--plot", png)
            with open(png, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            for theta, inf, T in (("100", 0.7, 400), ("120", 0.7, 900), ("125", 0.2, 300)):
                r = rows[theta]
                self.assertAlmostEqual(float(r["eta_inf"]), inf, delta=0.01, msg=r)
                self.assertAlmostEqual(float(r["T_s"]), T, delta=0.05 * T, msg=r)
                self.assertLessEqual(float(r["T_lo_s"]), float(r["T_s"]))
                self.assertGreaterEqual(float(r["T_hi_s"]), float(r["T_s"]))
            # The seeds' offsets (SE 0.0086 at 100 deg) are what eta_inf's error is.
            spread = statistics.stdev(self.OFFSETS) / math.sqrt(8)
            self.assertAlmostEqual(float(rows["100"]["eta_inf_se"]), spread, delta=0.5 * spread)
            self.assertEqual(rows["100"]["verdict"], "relaxed")
            self.assertEqual(rows["120"]["verdict"], "still relaxing")
            # Over 1200-1800 s, 0.6 exp(-t / 900) averages 0.11.
            self.assertAlmostEqual(float(rows["120"]["gap"]), 0.11, delta=0.02)
            self.assertEqual(rows["125"]["verdict"], "relaxed")
            self.assertEqual(rows["130"]["verdict"], "no plateau in sight")  # a ramp
            self.assertEqual(rows["140"]["verdict"], "flat")

    def test_a_noisy_but_clear_rise_is_no_flat_point(self):
        with tempfile.TemporaryDirectory() as d:
            work = os.path.join(d, "w.d")
            # A rise of 0.1 over the fit window under sample noise of 0.15: far
            # beyond one sample's noise, well within what 8 x 900 samples pin down.
            self.write_point(work, 100, 2700, lambda t: 0.7 - 0.3 * math.exp(-t / 600), 0.3, 0.15)
            rows, _ = self.run_on(work)
            self.assertNotEqual(rows["100"]["verdict"], "flat")
            self.assertAlmostEqual(float(rows["100"]["change"]), 0.3 * (math.exp(-1.5) - math.exp(-4.5)),
                                   delta=3 * float(rows["100"]["change_se"]))

    def test_a_late_window_and_a_short_relaxation(self):
        with tempfile.TemporaryDirectory() as d:
            work = os.path.join(d, "w.d")
            # T = 20 s seen from 1200 s on, after a step at 1200 s: exp(-t / T) of
            # the absolute time would vanish below rounding; from the window's start it does not.
            self.write_point(work, 100, 2700,
                             lambda t: 0.3 if t < 1200 else 0.7 - 0.4 * math.exp(-(t - 1200) / 20),
                             0.3, 0.005)
            rows, _ = self.run_on(work, "--from", "1200")
            self.assertAlmostEqual(float(rows["100"]["T_s"]), 20, delta=2)

    def test_too_few_seeds_and_other_grids(self):
        with tempfile.TemporaryDirectory() as d:
            work = os.path.join(d, "w.d")
            self.write_point(work, 100, 2700, lambda t: 0.7 - 0.6 * math.exp(-t / 400), 1, 0.01,
                             seeds=2)
            # Three runs sampled every 2 s, three every 5 s, one of them longer.
            self.write_point(work, 120, 1800, lambda t: 0.7 - 0.6 * math.exp(-t / 600), 0.3, 0.01,
                             seeds=3)
            for seed, end in ((4, 1800), (5, 1800), (6, 2000)):
                name = f"trap.theta=120,seed={seed}"
                t = list(range(0, end + 1, 5))
                write_series(work, name, t, [0.7 - 0.6 * math.exp(-ti / 600) for ti in t])
                open(os.path.join(work, name + ".csv"), "w").close()
            rows, p = self.run_on(work)
            self.assertEqual(rows["100"]["verdict"], "undecided (2 runs)")
            self.assertEqual(rows["120"]["runs"], "6")
            self.assertAlmostEqual(float(rows["120"]["T_s"]), 600, delta=30)
            self.assertIn("1 of 6 runs read only to 1800 s", p.stderr)
            assert_refused(self, "no column 'eta[2]' (--column)", "relaxation.py", work,
                           "--column", "eta[2]")
            assert_refused(self, "--from 1500 s: must be before the last third", "relaxation.py",
                           work, "--from", "1500")


class SortingPurity(unittest.TestCase):
    def test_purity_per_run_then_over_seeds(self):
        with tempfile.TemporaryDirectory() as d:
            work = os.path.join(d, "w.d")
            os.makedirs(work)
            # B.tau=1: purities 0.9, 0.8, 0.7 (A 9/80/70, B 1/20/30: per run 0.8 on
            # average, pooled 159/210); B.tau=5: one run with nothing at rest (no
            # purity), one at 0.5; B.tau=20: nothing at rest at all.
            for tau, seed, na, nb in (("1", 1, 9, 1), ("1", 2, 80, 20), ("1", 3, 70, 30),
                                      ("5", 1, 0, 0), ("5", 2, 30, 30), ("20", 1, 0, 0),
                                      ("20", 2, 0, 0)):
                with open(os.path.join(work, f"B.tau={tau},seed={seed}.csv"), "w") as f:
                    f.write("eta_mean,n_rest_A_mean,n_rest_B_mean,rods\n"
                            f"0.5,{na},{nb},375\n")
            # B.tau=1's runs kept their series: purity 0.9 over the middle third
            # (A 90, B 10 at rest) and 0.8 over the last (A 80, B 20): a drift of -0.1.
            for seed in (1, 2, 3):
                with gzip.open(os.path.join(work, f"B.tau=1,seed={seed}.ts.csv.gz"), "wt",
                               newline="") as f:
                    w = csv.writer(f)
                    w.writerow(["time[s]", "eta[1]", "n_rest_A[rods]", "n_rest_B[rods]"])
                    for t in range(0, 901, 2):
                        na_t, nb_t = (90, 10) if t <= 600 else (80 + seed, 20 - seed)
                        w.writerow([t, 0.5, na_t, nb_t])
            out = os.path.join(d, "purity.csv")
            p = script("sorting_purity.py", work, "--counts", "A=150,B=225", "--out", out)
            self.assertEqual(p.returncode, 0, p.stderr)
            rows = {r["B.tau"]: r for r in read(out)}
            self.assertAlmostEqual(float(rows["1"]["purity"]), 0.8)
            self.assertAlmostEqual(float(rows["1"]["purity_se"]), 0.1 / math.sqrt(3), places=3)
            self.assertAlmostEqual(float(rows["1"]["purity_pooled"]), 159 / 210, places=3)
            # (53 / 150) / (17 / 225) = 4.68
            self.assertAlmostEqual(float(rows["1"]["selectivity"]), 4.68, places=2)
            self.assertAlmostEqual(float(rows["5"]["selectivity"]), 1.5, places=2)
            self.assertEqual(rows["20"]["selectivity"], "nan")
            # Last third 0.81, 0.82, 0.83 against 0.9: -0.08 on average, beyond the
            # last third's SE (0.006).
            self.assertAlmostEqual(float(rows["1"]["purity_drift"]), -0.08, places=3)
            self.assertEqual(rows["1"]["purity_drift_within_error"], "false")
            self.assertNotIn("purity_drift", {k for k, v in rows["5"].items() if v})
            self.assertIn("| w.d | B.tau=20 | 2 (0 with rods at rest) | 0.0 ± 0.0 | 0.0 ± 0.0 | - | - |",
                          p.stdout)
            self.assertEqual(rows["5"]["runs_with_rods_at_rest"], "1")
            self.assertAlmostEqual(float(rows["5"]["purity"]), 0.5)
            self.assertEqual(rows["1"]["mixture_share"], "0.4")
            self.assertIn("| w.d | B.tau=5 | 2 (1 with rods at rest) |", p.stdout)
            open(os.path.join(work, "notes.csv"), "w").close()  # not a run: left out
            open(os.path.join(work, "tmpk3x.csv"), "w").close()  # a run under way: not read
            p = script("sorting_purity.py", work, "--counts", "A=150, B=225")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("notes.csv: not a run's summary", p.stderr)
            self.assertNotIn("tmpk3x", p.stderr)
            assert_refused(self, "two species", "sorting_purity.py", work, "--counts", "A=150")
            assert_refused(self, "species A, B", "sorting_purity.py", work, "--counts", "A=150,RT=225")


class ReferenceRows(unittest.TestCase):
    def test_rows_picked_by_value_and_given_the_new_key(self):
        with tempfile.TemporaryDirectory() as d:
            src = os.path.join(d, "sweep.csv")
            with open(src, "w") as f:
                f.write("run,epsilon,trap.theta,seed,eta_mean\n"
                        "0,0.5,60,1,0.9\n1,0.70,60,1,0.8\n2,0.7,140,1,0.01\n")
            out = os.path.join(d, "ref.csv")
            p = script("reference_rows.py", src, "--where", "epsilon=0.7", "--set", "fill=1.2",
                       "--out", out)
            self.assertEqual(p.returncode, 0, p.stderr)
            rows = read(out)
            self.assertEqual([r["run"] for r in rows], ["1", "2"])  # 0.70 is 0.7
            self.assertEqual({r["fill"] for r in rows}, {"1.2"})
            with open(out) as f:
                self.assertEqual(f.readline().strip(), "run,fill,epsilon,trap.theta,seed,eta_mean")
            assert_refused(self, "no row of", "reference_rows.py", src, "--where", "epsilon=0.9",
                           "--set", "fill=1.2", "--out", out)
            assert_refused(self, "--where mu: no such column", "reference_rows.py", src, "--where",
                           "mu=0", "--set", "fill=1.2", "--out", out)
            assert_refused(self, "has that column already", "reference_rows.py", src, "--set",
                           "seed=1", "--out", out)
            assert_refused(self, "give KEY=VALUE", "reference_rows.py", src, "--set", "fill",
                           "--out", out)


class PlugGrowth(unittest.TestCase):
    def test_rate_start_and_end_per_point_and_radius(self):
        with tempfile.TemporaryDirectory() as d:
            small, empty = os.path.join(d, "r1.5.d"), os.path.join(d, "r0.d")
            t = [0, 500, 1000, 1500]
            # n_trap = rods + 5: from 20 rods in the trap, growing by 4, 5 and 6 rods per 500 s
            # over the window; after it, whatever it does is not read.
            for seed, step in ((1, 4), (2, 5), (3, 6)):
                rods = [15 + step * k for k in range(3)] + [0]
                write_series(small, f"trap.theta=100,seed={seed}", t, [PER_ROD * x for x in rods])
            # From empty at 120 deg: one run stays at 3 rods, one drains from 9 to 1.
            write_series(empty, "trap.theta=120,seed=1", t, [PER_ROD * x for x in (-2, -2, -2, -2)])
            write_series(empty, "trap.theta=120,seed=2", t, [PER_ROD * x for x in (4, 0, -4, -4)])
            out = os.path.join(d, "growth.csv")
            p = script("plug_growth.py", small, empty, "--radius", f"{small}=1.5", "--radius",
                       f"{empty}=0", "--window", "1000", "--out", out)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("| trap.theta=100 | 1.5 | 3 | 20 ± 0 | 10 ± 1.15 | 30 ± 1.15 | 3/3 | 3/3 | 0/3 |", p.stdout)
            rows = read(out)
            self.assertEqual([(r["trap.theta"], r["plug_radius_cm"], r["runs"]) for r in rows],
                             [("100", "1.5", "3"), ("120", "0", "2")])
            a, b = rows
            self.assertAlmostEqual(float(a["n0_mean"]), 20)
            self.assertAlmostEqual(float(a["rate_per_ks_mean"]), 10)  # (8 + 10 + 12) / 3 rods per ks
            self.assertAlmostEqual(float(a["rate_per_ks_se"]), 2 / math.sqrt(3), places=2)
            self.assertAlmostEqual(float(a["n_end_mean"]), 30)  # the last fifth: t = 1000 s
            self.assertEqual((a["grew"], a["emptied"]), ("3", "0"))
            self.assertAlmostEqual(float(b["rate_per_ks_mean"]), -4)  # (0 - 8) / 2
            self.assertEqual((b["grew"], b["emptied"]), ("0", "2"))  # 3 and 1 rods: below 5
            self.assertEqual(b["kept_half"], "1")  # 3 of 3 rods kept, 1 of 9 not
            p = script("plug_growth.py", small, empty, "--radius", f"{small}=1.5", "--radius",
                       f"{empty}=0", "--window", "1000", "--only", "trap.theta=120", "--by", "trap.theta",
                       "--plot", os.path.join(d, "n_t.png"), "--out", out)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual([r["plug_radius_cm"] for r in read(out)], ["0"])
            self.assertTrue(os.path.getsize(os.path.join(d, "n_t.png")) > 0)
            # With output.trap-flux's columns, the plug's influx and expulsion per ks; a first
            # sample's -1 (not measured) is left out.
            flux = os.path.join(d, "flux.d")
            os.makedirs(flux)
            with gzip.open(os.path.join(flux, "trap.theta=100,seed=1.ts.csv.gz"), "wt", newline="") as f:
                w = csv.writer(f)
                w.writerow(["time[s]", "n_trap_A[rods]", "joined_A[rods]", "released_A[rods]"])
                w.writerows([[0, 50, -1, -1], [500, 52, 7, 3], [1000, 54, 5, 1], [1500, 0, 99, 99]])
            p = script("plug_growth.py", flux, "--radius", f"{flux}=2", "--window", "1000", "--out", out)
            self.assertEqual(p.returncode, 0, p.stderr)
            (r,) = read(out)
            self.assertAlmostEqual(float(r["joined_per_ks_mean"]), 12)  # (7 + 5) per 1000 s
            self.assertAlmostEqual(float(r["released_per_ks_mean"]), 4)
            self.assertIn("| 12 ± nan | 4 ± nan |", p.stdout)
            self.assertNotIn("arrived", p.stdout)  # shown only where a run has them
            # With output.plug-exchange's too: arrivals on and escapes from the plug.
            with gzip.open(os.path.join(flux, "trap.theta=100,seed=2.ts.csv.gz"), "wt", newline="") as f:
                w = csv.writer(f)
                w.writerow(["time[s]", "n_trap_A[rods]", "joined_A[rods]", "released_A[rods]",
                            "arrived_A[rods]", "escaped_A[rods]"])
                w.writerows([[0, 50, -1, -1, -1, -1], [500, 52, 9, 5, 3, 1], [1000, 54, 7, 3, 2, 0]])
            p = script("plug_growth.py", flux, "--radius", f"{flux}=2", "--window", "1000", "--out", out)
            self.assertEqual(p.returncode, 0, p.stderr)
            (r,) = read(out)
            self.assertAlmostEqual(float(r["joined_per_ks_mean"]), 14)  # (12 + 16) / 2
            self.assertNotIn("arrived_per_ks_mean", r)  # seed 1 has no such column
            self.assertIn("| 14 ± 2 | 6 ± 2 |", p.stdout)
            os.remove(os.path.join(flux, "trap.theta=100,seed=1.ts.csv.gz"))
            p = script("plug_growth.py", flux, "--radius", f"{flux}=2", "--window", "1000", "--out", out)
            self.assertIn("| arrived (rods/ks, ± SE) | escaped (rods/ks, ± SE) |", p.stdout)
            self.assertIn("| 16 ± nan | 8 ± nan | 5 ± nan | 1 ± nan |", p.stdout)
            (r,) = read(out)
            self.assertAlmostEqual(float(r["arrived_per_ks_mean"]), 5)
            self.assertAlmostEqual(float(r["escaped_per_ks_mean"]), 1)
            assert_refused(self, "no key box.side (--by)", "plug_growth.py", small, "--radius",
                           f"{small}=1.5", "--by", "box.side")
            assert_refused(self, "no --radius", "plug_growth.py", small, "--radius", f"{empty}=0")
            assert_refused(self, "before the window's 2000 s", "plug_growth.py", small, "--radius",
                           f"{small}=1.5", "--window", "2000")
            assert_refused(self, "give WORKDIR=CM", "plug_growth.py", small, "--radius", f"{small}=-1")
            assert_refused(self, "--window 0.0: give a window > 0 s", "plug_growth.py", small,
                           "--radius", f"{small}=1", "--window", "0")


def write_exchange(workdir, name, held, counts):
    """A series with output.plug-exchange's columns: held per sample (2 s apart), and per
    interval the (arrived, escaped) that counts(held at its start) gives."""
    os.makedirs(workdir, exist_ok=True)
    with gzip.open(os.path.join(workdir, name + ".ts.csv.gz"), "wt", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time[s]", "n_trap_A[rods]", "held_A[rods]", "arrived_A[rods]", "escaped_A[rods]"])
        for k, h in enumerate(held):
            arrived, escaped = counts(held[k - 1]) if k else (-1, -1)
            w.writerow([2 * k, h, h, arrived, escaped])


class FluxBalance(unittest.TestCase):
    def test_rates_by_the_size_at_each_interval_start_with_a_jackknife_over_runs(self):
        with tempfile.TemporaryDirectory() as d:
            small, large = os.path.join(d, "r1.d"), os.path.join(d, "r2.d")
            # Held 10 then 30: from 10 rods each interval brings arrivals (1, then 2 in the
            # second run), from 30 one escape.
            write_exchange(small, "trap.theta=140,seed=1", [10] * 25 + [30] * 26,
                           lambda h: (1, 0) if h < 20 else (0, 1))
            write_exchange(large, "trap.theta=140,seed=2", [10] * 10 + [30] * 41,
                           lambda h: (2, 0) if h < 20 else (0, 1))
            out = os.path.join(d, "fb.csv")
            p = script("flux_balance.py", small, large, "--bin", "20", "--min-runs", "2", "--out", out)
            self.assertEqual(p.returncode, 0, p.stderr)
            rows = read(out)
            self.assertEqual([(r["held_lo"], r["held_hi"], r["runs"]) for r in rows],
                             [("0", "20", "2"), ("20", "40", "2")])
            # Bin 0: 25 + 20 arrivals over 50 + 20 s, pooled; left out in turn, the runs give 1000
            # and 500 per ks, so the jackknife error is sqrt(1/2 (250^2 + 250^2)) = 250.
            self.assertAlmostEqual(float(rows[0]["arrived_per_ks"]), 1000 * 45 / 70, places=1)
            self.assertAlmostEqual(float(rows[0]["arrived_se"]), 250, places=3)
            self.assertEqual((rows[0]["escaped_per_ks"], rows[1]["arrived_per_ks"]), ("0", "0"))
            self.assertEqual((rows[1]["escaped_per_ks"], rows[1]["net_per_ks"], rows[1]["net_se"]),
                             ("500", "-500", "0"))
            self.assertIn("net changes sign downward", p.stderr)
            self.assertIn("at N = 20 held rods", p.stderr)
            self.assertIn("| 2 (2) |", p.stdout)
            assert_refused(self, "no bin has 3 or more runs", "flux_balance.py", small, large)
            # Another angle is another point: pooled only when picked out.
            write_exchange(large, "trap.theta=120,seed=1", [10] * 51, lambda h: (1, 1))
            assert_refused(self, "the runs are of 2 points", "flux_balance.py", small, large, "--min-runs", "1")
            p = script("flux_balance.py", small, large, "--only", "trap.theta=140", "--min-runs", "2")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("2 runs of trap.theta=140", p.stdout)
            write_series(os.path.join(d, "plain.d"), "trap.theta=140,seed=1", [0, 2, 4], [0.1, 0.1, 0.1])
            assert_refused(self, "run with --output.plug-exchange true", "flux_balance.py",
                           os.path.join(d, "plain.d"))
            assert_refused(self, "--bin 0.0: give a width > 0 rods", "flux_balance.py", small, "--bin", "0")

    def test_one_seed_is_one_unit_a_crossing_within_its_errors_is_not_said_flags_must_agree(self):
        with tempfile.TemporaryDirectory() as d:
            a, b = os.path.join(d, "a.d"), os.path.join(d, "b.d")
            # Two radii cut from one source state (seed 1), and one other seed: net +1/-1 per
            # interval below/above 20 rods in the first two, the reverse in the third, so that
            # the sign change is within the spread over seeds.
            write_exchange(a, "trap.theta=140,seed=1", [10] * 26 + [30] * 25, lambda h: (1, 0) if h < 20 else (0, 1))
            write_exchange(b, "trap.theta=140,seed=1", [10] * 26 + [30] * 25, lambda h: (1, 0) if h < 20 else (0, 1))
            write_exchange(b, "trap.theta=140,seed=2", [10] * 26 + [30] * 25, lambda h: (0, 1) if h < 20 else (1, 0))
            out = os.path.join(d, "fb.csv")
            p = script("flux_balance.py", a, b, "--min-runs", "2", "--out", out)
            self.assertEqual(p.returncode, 0, p.stderr)
            rows = read(out)
            self.assertEqual([(r["runs"], r["groups"]) for r in rows], [("3", "2"), ("3", "2")])
            # Pooled: 26 + 26 - 26 net arrivals over 3 x 52 s; left out in turn, seed 1 gives -500
            # and seed 2 +500 per ks: a jackknife error of 500, where 3 runs as units would give less.
            self.assertAlmostEqual(float(rows[0]["net_per_ks"]), 1000 * 26 / 156, places=1)
            self.assertAlmostEqual(float(rows[0]["net_se"]), 500, places=1)
            self.assertNotIn("net changes sign", p.stderr)
            p = script("flux_balance.py", a, b, "--min-runs", "2", "--group", "run", "--out", out)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual([r["groups"] for r in read(out)], ["3", "3"])
            assert_refused(self, "no key tau (--group)", "flux_balance.py", a, "--group", "tau")
            with open(os.path.join(a, "flags.txt"), "w") as f:
                f.write("output.plug-exchange-margin=0.45\nplacement-file=a/{seed}.csv\n")
            with open(os.path.join(b, "flags.txt"), "w") as f:
                f.write("output.plug-exchange-margin=0\nplacement-file=b/{seed}.csv\n")
            assert_refused(self, "made with other flags (output.plug-exchange-margin)", "flux_balance.py", a, b)
            with open(os.path.join(b, "flags.txt"), "w") as f:
                f.write("output.plug-exchange-margin=0.45\nplacement-file=b/{seed}.csv\n")
            p = script("flux_balance.py", a, b, "--min-runs", "2")
            self.assertEqual(p.returncode, 0, p.stderr)  # the placement file alone differs


# abrods-thetac's table header.
THRESHOLD_HEAD = ("param,value,thetac_deg,thetac_lo_deg,thetac_hi_deg,eta_trapped,eta_free,seeds,"
                  "thetac_end_filled_deg,thetac_end_filled_lo_deg,thetac_end_filled_hi_deg,note\n")


class ThetacFitRows(unittest.TestCase):
    def test_phi_at_each_threshold_friction_left_out_shared_point_once(self):
        with tempfile.TemporaryDirectory() as d:
            head = THRESHOLD_HEAD
            tables = {"fill": "fill,0.6,110,105,115,0.8,0,4,,,,\nfill,1.2,126,120,128,0.8,0,8,,,,\n"
                              "fill,2.4,,,,0.9,0.3,4,,,,no threshold in range: no free plateau\n",
                      "box": "box.side,8.685,126,119,129,0.8,0,8,,,,\nbox.side,17.55,100,95,104,0.8,0,4,,,,\n",
                      "mu": "contact.rod-trap-friction,0.3,120,115,125,0.8,0,4,,,,\n",
                      "v": "v,0.34,126,119,129,0.8,0,8,,,,\nv,0.68,135,130,138,0.8,0,4,,,,\n"}
            paths = []
            for name, body in tables.items():
                paths.append(os.path.join(d, f"{name}.csv"))
                with open(paths[-1], "w") as f:
                    f.write(head + body)
            p = script("thetac_fit_rows.py", *paths, "--tau", "0.216")
            self.assertEqual(p.returncode, 0, p.stderr)
            rows = list(csv.DictReader(p.stdout.splitlines()))
            # fill 0.6, 1.2; box 17.55 (8.685 is fill 1.2's point); v 0.68
            self.assertEqual([r["source"] for r in rows],
                             ["fill.csv:fill=0.6", "fill.csv:fill=1.2", "box.csv:box.side=17.55",
                              "v.csv:v=0.68"])
            # phi = fill L^2 sin(theta_c) / 2 / side^2, L = 4.5 cm
            want = 0.6 * 4.5 ** 2 * math.sin(math.radians(110)) / 2 / 8.685 ** 2
            self.assertAlmostEqual(float(rows[0]["value"]), want, places=5)
            want = 1.2 * 4.5 ** 2 * math.sin(math.radians(100)) / 2 / 17.55 ** 2
            self.assertAlmostEqual(float(rows[2]["value"]), want, places=5)
            self.assertEqual((rows[3]["param"], rows[3]["value"]), ("v", "0.68"))
            self.assertAlmostEqual(float(rows[3]["phi"]),
                                   1.2 * 4.5 ** 2 * math.sin(math.radians(135)) / 2 / 8.685 ** 2, places=5)
            self.assertEqual({r["tau"] for r in rows}, {"0.216"})
            self.assertIn("fill=2.4: no threshold in range, left out", p.stderr)
            self.assertIn("param contact.rod-trap-friction left out", p.stderr)
            self.assertIn("box.side=8.685: the threshold of fill.csv:fill=1.2", p.stderr)
            self.assertIn("v=0.34: the threshold of fill.csv:fill=1.2", p.stderr)
            # At another default speed the v family's 0.34 cm/s row is a point of its own.
            p = script("thetac_fit_rows.py", *paths, "--tau", "0.216", "--v", "0.5")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("v.csv:v=0.34", [r["source"] for r in csv.DictReader(p.stdout.splitlines())])
            assert_refused(self, "nothing.csv: no such file", "thetac_fit_rows.py",
                           os.path.join(d, "nothing.csv"), "--tau", "0.2")
            assert_refused(self, "must be positive", "thetac_fit_rows.py", paths[0], "--tau", "0")

    def test_the_half_filled_threshold_and_an_open_interval_left_out(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "box_plug.csv")
            with open(path, "w") as f:
                f.write(THRESHOLD_HEAD + "box.side,12.285,,,,0.8,0.2,4,133,120,,no threshold in range\n"
                        "box.side,17.55,,,,0.8,0.2,4,131,121,139,no threshold in range\n")
            p = script("thetac_fit_rows.py", path, "--tau", "0.216", "--estimator", "half")
            self.assertEqual(p.returncode, 0, p.stderr)
            rows = list(csv.DictReader(p.stdout.splitlines()))
            self.assertEqual([(r["source"], r["thetac_deg"], r["thetac_lo_deg"], r["thetac_hi_deg"])
                              for r in rows], [("box_plug.csv:box.side=17.55", "131", "121", "139")])
            self.assertIn("box.side=12.285: the threshold's interval is open at one end", p.stderr)
            want = 1.2 * 4.5 ** 2 * math.sin(math.radians(131)) / 2 / 17.55 ** 2
            self.assertAlmostEqual(float(rows[0]["value"]), want, places=5)
            # The plateau estimator has none of them.
            assert_refused(self, "no rows", "thetac_fit_rows.py", path, "--tau", "0.216")

    def test_an_epsilon_sweep_gives_rows_of_its_persistence(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "eps.csv")
            with open(path, "w") as f:
                f.write(THRESHOLD_HEAD + "epsilon,0.7,126,119,128,0.8,0,8,,,,\nepsilon,0.8,101,94,103,0.2,0,8,,,,\n")
            p = script("thetac_fit_rows.py", path, "--tau", "0.216")
            self.assertEqual(p.returncode, 0, p.stderr)
            rows = list(csv.DictReader(p.stdout.splitlines()))
            tau = noise.persistence_of(os.path.join(ROOT, noise.KICK_MAPPING))
            self.assertEqual([r["param"] for r in rows], ["tau", "tau"])
            for r, eps, theta in zip(rows, (0.7, 0.8), (126, 101)):
                # the mapping's persistence, not --tau, in both the value and the tau column
                self.assertAlmostEqual(float(r["value"]), tau(eps), places=4)
                self.assertEqual(r["value"], r["tau"])
                self.assertAlmostEqual(float(r["phi"]), 1.2 * 4.5 ** 2 * math.sin(math.radians(theta)) / 2
                                       / 8.685 ** 2, places=5)
            with open(path, "a") as f:
                f.write("epsilon,5,90,85,95,0.8,0,8,,,,\n")
            assert_refused(self, "epsilon=5 is outside the measured mapping", "thetac_fit_rows.py", path,
                           "--tau", "0.216")



class TheoryBoxThreshold(unittest.TestCase):
    def test_the_threshold_carried_solves_the_power_law_at_its_own_phi(self):
        def row(args, alpha):
            p = script("theory_box_threshold.py", *args)
            self.assertEqual(p.returncode, 0, p.stderr)
            cells = next(l for l in p.stdout.splitlines() if l.startswith(f"| {alpha} |")).split("|")
            return float(cells[3].strip().rstrip("°")), float(cells[4])

        # The same box gives the threshold back.
        self.assertAlmostEqual(row(("--theta", "133", "--from-side", "12.285", "--to-side", "12.285"), 2)[0],
                               133.0, places=1)
        # A larger box: theta_2 = theta_1 (phi_2(theta_2) / phi_1)^(1/(1+alpha)), phi from
        # A_t = L^2 sin(theta) / 2 and fill 1.2, recomputed here rather than trusted.
        def phi(theta, side):
            return 1.2 * 4.5 ** 2 * math.sin(math.radians(theta)) / 2 / side ** 2

        for alpha in (2, 3):
            t2, phi2 = row(("--theta", "140", "--from-side", "8.685", "--to-side", "17.55"), alpha)
            self.assertAlmostEqual(phi2, phi(t2, 17.55), places=4)
            self.assertAlmostEqual(t2, 140 * (phi(t2, 17.55) / phi(140, 8.685)) ** (1 / (1 + alpha)), delta=0.06)
            self.assertLess(t2, 140)
        # A bound carries over: a higher threshold in one box, a higher one in the other.
        self.assertLess(row(("--theta", "133", "--from-side", "12.285", "--to-side", "17.55"), 2)[0],
                        row(("--theta", "140", "--from-side", "12.285", "--to-side", "17.55"), 2)[0])
        assert_refused(self, "--theta 180: give an angle in (0, 180) degrees", "theory_box_threshold.py",
                       "--theta", "180", "--from-side", "1", "--to-side", "2")
        assert_refused(self, "--to-side 0: must be positive", "theory_box_threshold.py",
                       "--theta", "100", "--from-side", "1", "--to-side", "0")
        assert_refused(self, "--alpha -1: must be in [0, inf)", "theory_box_threshold.py",
                       "--theta", "100", "--from-side", "1", "--to-side", "2", "--alpha", "-1")


class H3Flags(unittest.TestCase):
    FAKE = """#!/usr/bin/env python3
import sys
a = sys.argv[1:]
path = a[a.index("--output.timeseries") + 1]
deep = 0.1 if "--substeps" in a else 0.3  # the finer setting's contacts are shallower
with open(path, "w") as f:
    f.write("time[s],overlap_p90[mm],overlap_max[mm]\\n")
    for t in range(2, 21, 2):
        f.write(f"{t},{0.01 * t},{deep if t > 10 else 0.5}\\n")
print("turn-sweep 0.07 cm: 2.5 Box2D steps per step (this process), at most 3")
"""

    def test_contacts_after_the_skip_and_cost_ratios_over_alternated_rounds(self):
        with tempfile.TemporaryDirectory() as d:
            fake = os.path.join(d, "abrods")
            with open(fake, "w") as f:
                f.write(self.FAKE)
            os.chmod(fake, 0o755)
            out = os.path.join(d, "h3.csv")
            p = script("h3_flags.py", "--binary", fake, "--out", out, "--duration", "20", "--skip", "10",
                       "--rounds", "2")
            self.assertEqual(p.returncode, 0, p.stderr)
            rows = read(out)
            self.assertEqual(len(rows), 8)  # 4 settings x 2 rounds, in turn
            self.assertEqual([r["round"] for r in rows], ["1"] * 4 + ["2"] * 4)
            # The samples up to 10 s (0.5 mm) are left out: worst 0.3, all deeper than 0.2 mm.
            self.assertEqual((rows[0]["worst_mm"], rows[0]["deeper_than_0.2mm"], rows[0]["samples"]),
                             ("0.3", "1", "5"))
            self.assertEqual((rows[1]["worst_mm"], rows[1]["deeper_than_0.2mm"]), ("0.1", "0"))
            self.assertEqual(rows[0]["median_p90_mm"], "0.16")  # 0.12 ... 0.20
            p = script("h3_flags.py", "--table", out)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("| --substeps 48 | 2.5 | 0.1 | 0 | 0.16 |", p.stdout)
            self.assertIn("2 rounds of 4 runs of 20 s, alternated", p.stderr)
            # A run that is not reproducible across rounds is refused.
            rows[5]["worst_mm"] = "0.2"
            with open(out, "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=list(rows[0]))
                w.writeheader()
                w.writerows(rows)
            assert_refused(self, "--substeps 48: the rounds' contacts differ", "h3_flags.py", "--table", out)
            assert_refused(self, "--table nothing.csv: no such file", "h3_flags.py", "--table", "nothing.csv")
            assert_refused(self, "--skip 20: give 0 <= skip < --duration", "h3_flags.py", "--binary", fake,
                           "--out", out, "--duration", "20", "--skip", "20")


class ThetacV2Tau(unittest.TestCase):
    def test_both_routes_on_one_axis_with_the_theory_through_a_row(self):
        with tempfile.TemporaryDirectory() as d:
            head = THRESHOLD_HEAD
            eps, speed = os.path.join(d, "eps.csv"), os.path.join(d, "speed.csv")
            with open(eps, "w") as f:
                f.write(head + "epsilon,0.7,125,120,128,0.8,0.006,8,131.25,126,135,\n"
                               "epsilon,1.0,,,,0.02,0.01,8,,,,no threshold in range: plateaus differ\n")
            with open(speed, "w") as f:
                f.write(head + "v,0.68,,,,0.9,0.23,4,,,,no threshold in range: no free plateau\n")
            out = os.path.join(d, "v2tau.csv")
            p = script("thetac_v2tau.py", f"{eps}:v=0.34", f"{speed}:epsilon=0.7", "--through", "eps.csv=0.7",
                       "--out", out)
            self.assertEqual(p.returncode, 0, p.stderr)
            # tau is the measured mapping's, at a measured epsilon exactly 1 / D_r.
            with open(os.path.join(ROOT, "docs", "data", "noise", "kick_mapping.csv")) as f:
                tau = {float(r["epsilon_per_cm"]): float(r["tau_s"]) for r in csv.DictReader(f)
                       if r["kick_persistence"] == "friction"}
            rows = {(float(r["v"]), float(r["epsilon"])): r for r in read(out)}
            x_ref = 0.34 ** 2 * tau[0.7]
            for (v, e), r in rows.items():
                x = v ** 2 * tau[e]
                self.assertAlmostEqual(float(r["v2tau_cm2_per_s"]), x, delta=1e-5 * x)
                self.assertAlmostEqual(float(r["theory_alpha2_deg"]), 131.25 * (x / x_ref) ** (1 / 3), places=2)
                self.assertAlmostEqual(float(r["theory_alpha3_deg"]), 131.25 * (x / x_ref) ** (1 / 4), places=2)
                # The reference's interval [126, 135] carried through.
                self.assertAlmostEqual(float(r["theory_alpha2_lo_deg"]), 126 * (x / x_ref) ** (1 / 3), places=2)
                self.assertAlmostEqual(float(r["theory_alpha3_hi_deg"]), 135 * (x / x_ref) ** (1 / 4), places=2)
            self.assertEqual([rows[k]["state"] for k in ((0.34, 1.0), (0.34, 0.7), (0.68, 0.7))],
                             ["below the range: no trapped plateau", "threshold", "above the range: no free plateau"])
            self.assertEqual([float(r["v2tau_cm2_per_s"]) for r in read(out)],
                             sorted(float(r["v2tau_cm2_per_s"]) for r in read(out)))
            self.assertIn("> 180°", p.stdout)  # v = 0.68: 4 x v^2 tau, 200-214 deg with alpha = 2
            self.assertIn("≥ 178°", p.stdout)  # and 178-193 deg with alpha = 3 (126 x 4^(1/4) = 178.2)
            assert_refused(self, "give CSV:v=V or CSV:epsilon=E", "thetac_v2tau.py", f"{eps}:tau=1",
                           "--through", "eps.csv=0.7")
            assert_refused(self, "with epsilon fixed they must sweep v", "thetac_v2tau.py", f"{eps}:epsilon=0.7",
                           "--through", "eps.csv=0.7")
            assert_refused(self, "--through 'eps.csv=1.0'", "thetac_v2tau.py", f"{eps}:v=0.34",
                           "--through", "eps.csv=1.0")  # a row without a threshold



class SummarizePoints(unittest.TestCase):
    def test_only_filters_the_workdirs_that_name_the_key(self):
        with tempfile.TemporaryDirectory() as d:
            taper, bullet = os.path.join(d, "taper.d"), os.path.join(d, "bullet.d")
            os.makedirs(taper)
            os.makedirs(bullet)
            for eps, eta in (("0.7", (0.5, 0.7)), ("0.8", (0.1, 0.1))):
                for seed, x in enumerate(eta, 1):
                    with open(os.path.join(taper, f"epsilon={eps},trap.theta=100,seed={seed}.csv"), "w") as f:
                        f.write(f"eta_mean,rods\n{x},367\n")
            for seed, x in enumerate((0.2, 0.4, 0.6), 1):
                with open(os.path.join(bullet, f"trap.theta=100,seed={seed}.csv"), "w") as f:
                    f.write(f"eta_mean,rods\n{x},280\n")
            # A run in progress: abrods-sweep's temporaries (tmp*) are no finished run.
            for tmp in ("tmpab12cd.csv", "tmpab12cd.ts.csv"):
                with open(os.path.join(bullet, tmp), "w") as f:
                    f.write("eta_mean,rods\n0.9,280\n")
            # The taper's epsilon = 0.8 runs are left out; the bullet's, naming no epsilon, are kept.
            p = script("summarize_points.py", taper, bullet, "--only", "epsilon=0.7", "--label", "bullet.d=b")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("| taper.d | epsilon=0.7 | 100° | 2 | 0.6 ± 0.1 |", p.stdout)
            self.assertNotIn("epsilon=0.8", p.stdout)
            self.assertIn("| b | - | 100° | 3 | 0.4 ± 0.12 |", p.stdout)
            p = script("summarize_points.py", taper, "--only", "epsilon=0.9")
            self.assertNotEqual(p.returncode, 0)
            self.assertIn("no finished runs with epsilon=0.9", p.stderr)
            assert_refused(self, "summarize_points: --only 'epsilon': give KEY=V1,V2", "summarize_points.py",
                           taper, "--only", "epsilon")
        # One reading of a run's name for its summary and its time series.
        for name in ("epsilon=0.7,trap.theta=100,seed=2.csv", "epsilon=0.7,trap.theta=100,seed=2.ts.csv.gz"):
            self.assertEqual(runs.params_of("/x/" + name),
                             {"epsilon": "0.7", "trap.theta": "100", "seed": "2"})


class SpinWalk(unittest.TestCase):
    def test_the_walk_meets_its_diffusive_limit_and_bad_input_is_refused(self):
        p = script("spin_walk.py", "--epsilon", "0.7", "--walkers", "4000", "--seed", "5")
        self.assertEqual(p.returncode, 0, p.stderr)
        row = [line for line in p.stdout.splitlines() if line.startswith("| 0.7 |")][0]
        ratio, se = (float(x) for x in row.split("|")[5].split("±"))
        # The limit is within a few percent of the exact walk at 3 epsilon* (docs/noise-models.md).
        self.assertLess(abs(ratio - 1.0), 4.0 * se + 0.05, row)
        for bad in ("x", "0", "-1"):
            assert_refused(self, "spin_walk: --epsilon", "spin_walk.py", "--epsilon", bad)


class FillTables(unittest.TestCase):
    def test_a_grown_sweep_joins_once_collected_whole_and_blocks_refills_only_free_blocks(self):
        import fill_tables
        with tempfile.TemporaryDirectory() as d:
            work = os.path.join(d, "strong.d")
            os.makedirs(work)
            with open(os.path.join(d, "strong.csv"), "w") as f:
                f.write("epsilon,trap.theta,seed\n" + "".join(f"0.8,{t},{s}\n" for t in (60, 80) for s in (1, 2))
                        + "0.9,60,1\n0.9,60,2\n")
            # 0.9 has half the grid's runs collected: left out until it has them all.
            self.assertEqual(fill_tables.collected(work, "epsilon"), ["0.8"])
            files = [os.path.join(work, f"epsilon={e},trap.theta=60,seed=1.csv") for e in ("0.8", "0.9")]
            self.assertEqual(fill_tables.kept(files, "epsilon", ["0.8"]), files[:1])
        table = {"A": (["tool", "--out", "a.csv"], False), "B": (["tool", "a.csv"], False),
                 "C": (["tool", "c"], False)}
        self.assertEqual(fill_tables.chosen(["--blocks", "A,C"], table), ["A", "C"])
        self.assertEqual(fill_tables.chosen(["--blocks", "A,B"], table), ["A", "B"])
        self.assertEqual(fill_tables.chosen([], table), ["A", "B", "C"])
        # A late block (evaluated when rendered) is judged by the command it gives now.
        table["L"] = lambda: (["tool", "a.csv", "--out", "l.csv"], False)
        self.assertEqual(fill_tables.chosen(["--blocks", "L,A"], table), ["L", "A"])
        for args, message in ((["--blocks", "B"], "B reads what A write(s); add them to --blocks"),
                              (["--blocks", "L"], "L reads what A write(s)"),
                              (["--blocks", "D"], "no block D"), (["--blocks"], "no block (none given)")):
            with self.assertRaises(SystemExit) as e:
                fill_tables.chosen(args, table)
            self.assertIn(message, str(e.exception.code))


if __name__ == "__main__":
    unittest.main()
