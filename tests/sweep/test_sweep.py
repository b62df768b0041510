#!/usr/bin/python3
"""The sweep driver and the theta_c estimator: shards merge to the unsplit
sweep; the estimator recovers a known step from synthetic eta(theta)."""
import csv
import fcntl
import hashlib
import os
import random
import select
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SWEEP = os.path.join(ROOT, "scripts", "abrods-sweep")
THETAC = os.path.join(ROOT, "scripts", "abrods-thetac")
BINARY = os.environ.get("ABRODS_BIN", os.path.join(ROOT, "build", "src", "abrods"))


def run(*args):
    return subprocess.run([sys.executable, *args], capture_output=True, text=True)


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


class ShardsMerge(unittest.TestCase):
    def test_two_shards_merge_to_the_unsplit_sweep(self):
        with tempfile.TemporaryDirectory() as d:
            common = ["--grid", "trap.theta=40,100", "--grid", "tau=5,inf", "--seeds", "2",
                      "--binary", BINARY, "--quiet", "--jobs", "2"]
            extra = ["--", "--duration", "2", "--dt", "0.02"]
            full = os.path.join(d, "full.csv")
            p = run(SWEEP, *common, "--out", full, *extra)
            self.assertEqual(p.returncode, 0, p.stderr)
            parts = []
            for i in range(2):
                part = os.path.join(d, f"part{i}.csv")
                p = run(SWEEP, *common, "--shard", f"{i}/2", "--out", part, *extra)
                self.assertEqual(p.returncode, 0, p.stderr)
                parts.append(part)
            merged = os.path.join(d, "merged.csv")
            p = run(SWEEP, "--merge", *parts, "--out", merged)
            self.assertEqual(p.returncode, 0, p.stderr)
            a, b = rows(full), rows(merged)
            self.assertEqual(len(a), 8)
            self.assertEqual([r["run"] for r in b], [str(k) for k in range(8)])
            for ra, rb in zip(a, b):
                ra.pop("wall_s")
                rb.pop("wall_s")
                self.assertEqual(ra, rb)
            # Each run really differs by its parameters and seed.
            self.assertEqual(len({(r["trap.theta"], r["tau"], r["seed"]) for r in a}), 8)
            # And names the build that made it.
            with open(os.path.realpath(BINARY), "rb") as f:
                sha = hashlib.sha256(f.read()).hexdigest()[:16]
            self.assertEqual({r["binary_sha256"] for r in a}, {sha})

    def test_more_seeds_reuse_the_runs_already_made(self):
        with tempfile.TemporaryDirectory() as d:
            work = os.path.join(d, "work")
            common = ["--grid", "trap.theta=40,100", "--workdir", work, "--binary", BINARY,
                      "--quiet", "--jobs", "2"]
            extra = ["--", "--duration", "2", "--dt", "0.02"]
            one = os.path.join(d, "one.csv")
            p = run(SWEEP, *common, "--seeds", "1", "--out", one, *extra)
            self.assertEqual(p.returncode, 0, p.stderr)
            # A workdir of the old layout (runs numbered in grid order) is
            # renamed after each run's own parameters.
            os.replace(os.path.join(work, "trap.theta=100,seed=1.csv"), os.path.join(work, "run000001.csv"))
            two = os.path.join(d, "two.csv")
            p = run(SWEEP, *common, "--seeds", "2", "--out", two, *extra)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(len(os.listdir(work)), 5)  # 4 runs and flags.txt
            old = {r["trap.theta"]: r for r in rows(one)}
            new = rows(two)
            self.assertEqual([(r["trap.theta"], r["seed"]) for r in new],
                             [("40", "1"), ("40", "2"), ("100", "1"), ("100", "2")])
            for r in new:
                if r["seed"] == "1":  # reused, not run again: the same wall time
                    self.assertEqual(r["wall_s"], old[r["trap.theta"]]["wall_s"])
                    self.assertEqual(r["eta_mean"], old[r["trap.theta"]]["eta_mean"])

    def test_timeseries_are_kept_beside_the_summaries(self):
        import gzip
        with tempfile.TemporaryDirectory() as d:
            work = os.path.join(d, "work")
            out = os.path.join(d, "out.csv")
            p = run(SWEEP, "--grid", "trap.theta=40", "--workdir", work, "--binary", BINARY,
                    "--quiet", "--timeseries", "--out", out, "--", "--duration", "4", "--dt", "0.02",
                    "--output.average-last", "1")
            self.assertEqual(p.returncode, 0, p.stderr)
            with gzip.open(os.path.join(work, "trap.theta=40,seed=1.ts.csv.gz"), "rt") as f:
                series = list(csv.DictReader(f))
            summary = rows(out)[0]
            self.assertEqual(len(series), int(summary["samples"]))
            mean = sum(float(r["polar_order[1]"]) for r in series) / len(series)
            self.assertAlmostEqual(mean, float(summary["polar_order_mean"]), places=6)
            self.assertEqual(sorted(os.listdir(work)),
                             ["flags.txt", "trap.theta=40,seed=1.csv",
                              "trap.theta=40,seed=1.ts.csv.gz"])

    def test_an_interrupted_run_resumes_from_its_checkpoint(self):
        with tempfile.TemporaryDirectory() as d:
            extra = ["--", "--duration", "4", "--dt", "0.02", "--output.average-last", "1"]
            common = ["--grid", "trap.theta=60", "--binary", BINARY, "--quiet",
                      "--checkpoint-every", "1"]
            straight = os.path.join(d, "straight.csv")
            p = run(SWEEP, *common, "--workdir", os.path.join(d, "w1"), "--out", straight, *extra)
            self.assertEqual(p.returncode, 0, p.stderr)
            # The same run stopped at 2 s, as a killed sweep leaves it: its
            # checkpoint where the sweep keeps it, and no summary.
            work = os.path.join(d, "w2")
            os.makedirs(work)
            ckpt = os.path.join(work, "trap.theta=60,seed=1.ckpt")
            half = subprocess.run([BINARY, "--quiet", "--seed", "1", "--duration", "2", "--dt", "0.02",
                                   "--output.average-last", "1", "--trap.theta", "60",
                                   "--output.checkpoint", ckpt, "--output.checkpoint-every", "1"],
                                  capture_output=True, text=True)
            self.assertEqual(half.returncode, 0, half.stderr)
            resumed = os.path.join(d, "resumed.csv")
            p = run(SWEEP, *common, "--workdir", work, "--out", resumed, *extra)
            self.assertEqual(p.returncode, 0, p.stderr)
            a, b = rows(straight)[0], rows(resumed)[0]
            for row in (a, b):
                row.pop("wall_s")
            self.assertEqual(a, b)
            # The checkpoint removed once the run is finished.
            self.assertEqual(sorted(os.listdir(work)), ["flags.txt", "trap.theta=60,seed=1.csv"])

    def test_an_unreadable_checkpoint_means_a_fresh_run(self):
        with tempfile.TemporaryDirectory() as d:
            work = os.path.join(d, "w")
            os.makedirs(work)
            with open(os.path.join(work, "trap.theta=60,seed=1.ckpt"), "w") as f:
                f.write("not a checkpoint")
            out = os.path.join(d, "o.csv")
            p = run(SWEEP, "--grid", "trap.theta=60", "--binary", BINARY, "--quiet",
                    "--checkpoint-every", "1", "--workdir", work, "--out", out,
                    "--", "--duration", "2", "--dt", "0.02")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("running it from the start", p.stderr)
            self.assertEqual(rows(out)[0]["time_s"], "2")

    def test_a_longer_duration_extends_the_runs_from_their_end_checkpoints(self):
        import gzip
        with tempfile.TemporaryDirectory() as d:
            common = ["--grid", "trap.theta=60,100", "--binary", BINARY, "--quiet", "--jobs", "2",
                      "--checkpoint-every", "1", "--keep-checkpoints", "--timeseries"]
            flags = ["--dt", "0.02", "--output.average-last", "0.5"]
            straight = os.path.join(d, "straight.csv")
            p = run(SWEEP, *common, "--workdir", os.path.join(d, "w1"), "--out", straight,
                    "--", "--duration", "4", *flags)
            self.assertEqual(p.returncode, 0, p.stderr)
            work = os.path.join(d, "w2")
            short = os.path.join(d, "short.csv")
            p = run(SWEEP, *common, "--workdir", work, "--out", short, "--", "--duration", "2",
                    *flags)
            self.assertEqual(p.returncode, 0, p.stderr)
            end = os.path.join(work, "trap.theta=60,seed=1.end.ckpt")
            self.assertTrue(os.path.exists(end))
            extended = os.path.join(d, "extended.csv")
            p = run(SWEEP, *common, "--workdir", work, "--out", extended, "--", "--duration", "4",
                    *flags)
            self.assertEqual(p.returncode, 0, p.stderr)
            # The old end (2 s) is one of the straight run's checkpoints, where it
            # rebuilt its engine too: the extended runs are the straight ones.
            for a, b, s in zip(rows(straight), rows(extended), rows(short)):
                self.assertGreaterEqual(float(b["wall_s"]), float(s["wall_s"]))  # both parts
                for row in (a, b):
                    row.pop("wall_s")
                self.assertEqual(a, b)
            for name in ("trap.theta=60,seed=1.ts.csv.gz", "trap.theta=100,seed=1.ts.csv.gz"):
                with gzip.open(os.path.join(d, "w1", name), "rb") as f1, \
                        gzip.open(os.path.join(work, name), "rb") as f2:
                    self.assertEqual(f1.read(), f2.read())
            # Its end checkpoint is now the new end's: a third sweep extends again.
            p = run(SWEEP, *common, "--workdir", work, "--out", extended, "--", "--duration", "5",
                    *flags)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual({r["time_s"] for r in rows(extended)}, {"5"})

    def test_an_interrupted_extension_continues_and_outputs_stay_whole(self):
        import gzip
        with tempfile.TemporaryDirectory() as d:
            flags = ["--dt", "0.02", "--output.average-last", "0.5"]
            straight = os.path.join(d, "straight.csv")
            p = run(SWEEP, "--grid", "trap.theta=60", "--binary", BINARY, "--quiet",
                    "--checkpoint-every", "1", "--timeseries", "--workdir", os.path.join(d, "w1"),
                    "--out", straight, "--", "--duration", "4", *flags)
            self.assertEqual(p.returncode, 0, p.stderr)
            work = os.path.join(d, "w2")
            # Made to 2 s with its series and end checkpoint ...
            p = run(SWEEP, "--grid", "trap.theta=60", "--binary", BINARY, "--quiet",
                    "--checkpoint-every", "1", "--keep-checkpoints", "--timeseries",
                    "--workdir", work, "--out", os.path.join(d, "a.csv"), "--",
                    "--duration=2", *flags)
            self.assertEqual(p.returncode, 0, p.stderr)
            # ... extended to 4 s, killed at 3 s: what the killed sweep leaves is
            # the extension's own checkpoint (here made by hand from the end one).
            name = "trap.theta=60,seed=1"
            ext = subprocess.run([BINARY, "--quiet", "--resume", os.path.join(work, name + ".end.ckpt"),
                                  "--duration", "3", "--output.checkpoint",
                                  os.path.join(work, name + ".ckpt"), "--output.summary", "",
                                  "--output.timeseries", ""], capture_output=True, text=True)
            self.assertEqual(ext.returncode, 0, ext.stderr)
            # The next sweep names neither --timeseries nor --checkpoint-every,
            # spells --duration apart and adds --threads: the same runs.
            out = os.path.join(d, "b.csv")
            p = run(SWEEP, "--grid", "trap.theta=60", "--binary", BINARY, "--quiet",
                    "--workdir", work, "--out", out, "--", "--threads", "2", "--duration", "4",
                    *flags)
            self.assertEqual(p.returncode, 0, p.stderr)
            a, b = rows(straight)[0], rows(out)[0]
            for row in (a, b):
                row.pop("wall_s")
            self.assertEqual(a, b)
            with gzip.open(os.path.join(d, "w1", name + ".ts.csv.gz"), "rb") as f1, \
                    gzip.open(os.path.join(work, name + ".ts.csv.gz"), "rb") as f2:
                self.assertEqual(f1.read(), f2.read())  # the series kept, and whole
            self.assertEqual(sorted(os.listdir(work)),
                             ["flags.txt", name + ".csv", name + ".end.ckpt", name + ".ts.csv.gz"])

    def test_a_duration_that_is_not_a_whole_number_of_steps_is_the_same_run(self):
        with tempfile.TemporaryDirectory() as d:
            base = ["--grid", "trap.theta=60", "--binary", BINARY, "--quiet",
                    "--workdir", os.path.join(d, "w"), "--out", os.path.join(d, "o.csv"),
                    "--", "--duration", "0.5", "--dt", "0.003"]
            for _ in range(2):  # 167 steps: time_s 0.501, reused the second time
                p = run(SWEEP, *base)
                self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(rows(os.path.join(d, "o.csv"))[0]["time_s"], "0.501")

    def test_runs_that_cannot_be_reused_are_refused(self):
        with tempfile.TemporaryDirectory() as d:
            work = os.path.join(d, "w")
            out = os.path.join(d, "o.csv")
            base = ["--grid", "trap.theta=60", "--binary", BINARY, "--quiet", "--workdir", work,
                    "--out", out]
            p = run(SWEEP, *base, "--", "--duration", "2", "--dt", "0.02")
            self.assertEqual(p.returncode, 0, p.stderr)
            # Longer, but no end checkpoint was kept.
            p = run(SWEEP, *base, "--", "--duration", "3", "--dt", "0.02")
            self.assertEqual(p.returncode, 1)
            self.assertIn("needs its end checkpoint", p.stderr)
            # No --duration: the scene's own (300 s), which the 2 s run is not.
            p = run(SWEEP, *base, "--", "--dt", "0.02")
            self.assertEqual(p.returncode, 1)
            self.assertIn("extending it to --duration 300", p.stderr)
            # Shorter than the run.
            p = run(SWEEP, *base, "--", "--duration", "1", "--dt", "0.02")
            self.assertEqual(p.returncode, 1)
            self.assertIn("longer than --duration 1", p.stderr)
            # Other flags than the workdir's runs were made with.
            p = run(SWEEP, *base, "--", "--duration", "2", "--dt", "0.01")
            self.assertEqual(p.returncode, 2)
            self.assertIn("differ from those the runs", p.stderr)
            self.assertIn("dt=0.02", p.stderr)
            # Reading what is there is always allowed, and says when the runs differ in length.
            p = run(SWEEP, *base, "--collect", "--", "--duration", "3", "--dt", "0.01")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertNotIn("different lengths", p.stderr)
            other = ["--grid", "trap.theta=100", "--binary", BINARY, "--quiet", "--workdir", work,
                     "--out", out]
            p = run(SWEEP, *other, "--", "--duration", "1", "--dt", "0.02")
            self.assertEqual(p.returncode, 0, p.stderr)
            p = run(SWEEP, "--grid", "trap.theta=60,100", *base[2:], "--collect", "--",
                    "--duration", "2", "--dt", "0.02")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("different lengths (time_s 1, 2 s)", p.stderr)
            # And keeping checkpoints needs checkpoints.
            p = run(SWEEP, *base, "--keep-checkpoints", "--", "--duration", "2", "--dt", "0.02")
            self.assertEqual(p.returncode, 2)
            self.assertIn("--checkpoint-every", p.stderr)

    def test_flags_name_each_runs_own_input(self):
        with tempfile.TemporaryDirectory() as d:
            # One placement file per run, told apart by its rod count.
            count = {("40", "1"): 2, ("40", "2"): 3, ("100", "1"): 4, ("100", "2"): 5}
            for (theta, seed), n in count.items():
                with open(os.path.join(d, f"theta={theta},seed={seed}.csv"), "w") as f:
                    f.write("species,x,y,angle\n" + "".join(f"A,1.0,{1.0 + k},0\n" for k in range(n)))
            base = ["--grid", "trap.theta=40,100", "--seeds", "2", "--binary", BINARY, "--quiet",
                    "--workdir", os.path.join(d, "w"), "--out", os.path.join(d, "o.csv")]
            template = os.path.join(d, "theta={trap.theta},seed={seed}.csv")
            p = run(SWEEP, *base, "--", "--duration", "1", "--dt", "0.02", "--placement", "file",
                    "--placement-file", template)
            self.assertEqual(p.returncode, 0, p.stderr)
            got = {(r["trap.theta"], r["seed"]): int(r["rods"]) for r in rows(os.path.join(d, "o.csv"))}
            self.assertEqual(got, count)
            # Recorded as written, so the same sweep again reuses its runs.
            with open(os.path.join(d, "w", "flags.txt")) as f:
                self.assertIn("placement-file=" + template, f.read())
            # Each run's input is recorded by its content: the same files reuse the runs...
            flags = ["--", "--duration", "1", "--dt", "0.02", "--placement", "file", "--placement-file", template]
            with open(os.path.join(d, "w", "trap.theta=100,seed=2.inputs")) as f:
                self.assertIn("placement-file=" + os.path.join(d, "theta=100,seed=2.csv") + " sha256=", f.read())
            p = run(SWEEP, *base, *flags)
            self.assertEqual(p.returncode, 0, p.stderr)
            # ...a file made again with other content refuses the run made from the old one...
            with open(os.path.join(d, "theta=100,seed=2.csv"), "a") as f:
                f.write("A,1.0,6.5,0\n")
            p = run(SWEEP, *base, *flags)
            self.assertEqual(p.returncode, 1)
            self.assertIn("trap.theta=100,seed=2.csv was made from " + os.path.join(d, "theta=100,seed=2.csv"),
                          p.stderr)
            self.assertIn("which now has sha256", p.stderr)
            p = run(SWEEP, *base, "--collect", *flags)
            self.assertEqual(p.returncode, 2)
            self.assertIn("a changed input is another run", p.stderr)
            # ...and removing the run makes it again, from the new file.
            for ext in (".csv", ".inputs"):
                os.unlink(os.path.join(d, "w", "trap.theta=100,seed=2" + ext))
            p = run(SWEEP, *base, *flags)
            self.assertEqual(p.returncode, 0, p.stderr)
            got = {(r["trap.theta"], r["seed"]): int(r["rods"]) for r in rows(os.path.join(d, "o.csv"))}
            self.assertEqual(got[("100", "2")], 6)
            # A dry run lists each run's flags filled in.
            p = run(SWEEP, *base, "--dry-run", "--", "--duration", "1", "--placement-file", template)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("--trap.theta 100 --seed 2 --duration 1 --placement-file "
                          + os.path.join(d, "theta=100,seed=2.csv"), p.stdout)
            # A name that is neither a grid key nor seed is refused before anything runs.
            p = run(SWEEP, *base, "--", "--duration", "1", "--placement-file", "{tau}.csv")
            self.assertEqual(p.returncode, 2)
            self.assertIn("{tau}, which is neither a --grid key (trap.theta) nor seed", p.stderr)
            # Without --duration the scene's own cannot be read through a template.
            p = run(SWEEP, *base, "--", "--placement", "file", "--placement-file", template)
            self.assertEqual(p.returncode, 2)
            self.assertIn("give --duration", p.stderr)

    def test_a_run_another_sweep_is_making_is_waited_for_then_reused(self):
        # The other sweep is this test holding one run's lock: the sweep makes the other run
        # first, then waits; released, the held run is made once.
        with tempfile.TemporaryDirectory() as d:
            wd = os.path.join(d, "w.d")
            os.makedirs(wd)
            done = os.path.join(wd, "trap.theta=100,seed=1.csv")
            other = os.path.join(wd, "trap.theta=120,seed=1.csv")
            p = None
            try:
                with open(done + ".lock", "a") as f:
                    fcntl.flock(f, fcntl.LOCK_EX)
                    p = subprocess.Popen([sys.executable, SWEEP, "--grid", "trap.theta=100,120", "--seeds",
                                          "1", "--jobs", "1", "--binary", BINARY, "--quiet", "--workdir",
                                          wd, "--out",
                                          os.path.join(d, "o.csv"), "--", "--duration", "1"],
                                         stderr=subprocess.PIPE, text=True)
                    ready, _, _ = select.select([p.stderr], [], [], 60)
                    self.assertTrue(ready, "the sweep said nothing in 60 s")
                    self.assertIn("is being made by another sweep: waiting for it", p.stderr.readline())
                    self.assertFalse(os.path.exists(done))
                    self.assertEqual(len(rows(other)), 1)  # not held: made before the wait
                _, err = p.communicate(timeout=120)
                self.assertEqual(p.returncode, 0, err)
            finally:
                if p is not None and p.poll() is None:
                    p.kill()
                    p.wait()
            self.assertEqual(len(rows(done)), 1)
            self.assertFalse(os.path.exists(done + ".lock"))  # its holder removed it

    def test_status_counts_what_is_finished_and_left(self):
        with tempfile.TemporaryDirectory() as d:
            work = os.path.join(d, "w")
            base = ["--grid", "trap.theta=40,100", "--binary", BINARY, "--quiet", "--workdir", work,
                    "--out", os.path.join(d, "o.csv")]
            extra = ["--", "--duration", "1", "--dt", "0.02"]
            p = run(SWEEP, *base, "--seeds", "1", *extra)
            self.assertEqual(p.returncode, 0, p.stderr)
            p = run(SWEEP, *base, "--seeds", "2", "--status", *extra)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("2 of 4 runs finished, 0 under way", p.stdout)
            self.assertIn("2 left, ~", p.stdout)
            self.assertIn("per 1 s run", p.stdout)
            self.assertEqual(len([n for n in os.listdir(work) if n.endswith(".csv")]), 2)  # ran nothing

    def test_bad_shard_is_refused(self):
        p = run(SWEEP, "--grid", "trap.theta=40", "--shard", "3/2", "--out", "/tmp/x.csv")
        self.assertEqual(p.returncode, 2)
        self.assertIn("--shard", p.stderr)


class ShardedSweepScript(unittest.TestCase):
    """bench/experiments/common.sh's sharded_sweep: SHARDS=A-B runs some shards and writes the
    sweep's CSV from every finished run; the whole sweep later reuses them."""

    def test_some_shards_first_then_the_rest(self):
        with tempfile.TemporaryDirectory() as d:
            script = os.path.join(d, "s.sh")
            with open(script, "w") as f:
                f.write(f"source {ROOT}/bench/experiments/common.sh\nDATA={d}\n"
                        "sharded_sweep t 2 --grid trap.theta=60,80 --seeds 2 --quiet -- --duration 0.1 --quiet\n")

            def sweep(shards=None):
                env = dict(os.environ, BINARY=BINARY, JOBS="2")
                env.pop("SHARDS", None)
                if shards is not None:
                    env["SHARDS"] = shards
                return subprocess.run(["bash", script], capture_output=True, text=True, env=env)

            p = sweep("1-1")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(sorted((r["trap.theta"], r["seed"]) for r in rows(os.path.join(d, "t.csv"))),
                             [("60", "2"), ("80", "2")])
            self.assertFalse([f for f in os.listdir(d) if ".part" in f])
            p = sweep()
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(len(rows(os.path.join(d, "t.csv"))), 4)
            for bad in ("0-2", "1-0", "x", "0"):
                p = sweep(bad)
                self.assertEqual(p.returncode, 2)
                self.assertIn(f"SHARDS={bad}: give A-B with 0 <= A <= B < 2", p.stderr)


class ThetacEstimator(unittest.TestCase):
    def synthetic(self, path, theta_c, trapped=0.8, free=0.02, noise=0.03, seeds=6):
        rng = random.Random(3)
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["run", "trap.theta", "tau", "seed", "eta_mean"])
            k = 0
            for tau, tc in theta_c.items():
                for theta in range(20, 170, 10):
                    for s in range(seeds):
                        eta = (trapped if theta < tc else free) + rng.gauss(0, noise)
                        w.writerow([k, theta, tau, s + 1, eta])
                        k += 1

    def test_recovers_a_known_step(self):
        with tempfile.TemporaryDirectory() as d:
            src, out = os.path.join(d, "s.csv"), os.path.join(d, "t.csv")
            truth = {"2": 77.0, "20": 123.0, "50": 141.0}
            self.synthetic(src, truth)
            p = run(THETAC, src, "--param", "tau", "--out", out, "--bootstrap", "500")
            self.assertEqual(p.returncode, 0, p.stderr)
            got = {r["value"]: r for r in rows(out)}
            for tau, tc in truth.items():
                r = got[tau]
                est, lo, hi = float(r["thetac_deg"]), float(r["thetac_lo_deg"]), float(r["thetac_hi_deg"])
                # The step lies between two sampled angles: the halfway crossing
                # is at their midpoint, within 5 degrees of the true step.
                self.assertLess(abs(est - tc), 5.0, r)
                self.assertLessEqual(lo, est)
                self.assertGreaterEqual(hi, est)
                self.assertEqual(r["param"], "tau")

    def test_no_contrast_means_no_threshold(self):
        with tempfile.TemporaryDirectory() as d:
            src = os.path.join(d, "s.csv")
            self.synthetic(src, {"0.1": 0.0}, trapped=0.0, free=0.0, noise=0.01)
            p = run(THETAC, src, "--param", "tau")
            self.assertEqual(p.returncode, 0, p.stderr)
            r = list(csv.DictReader(p.stdout.splitlines()))[0]
            self.assertEqual(r["thetac_deg"], "")


    def test_no_free_plateau_means_no_threshold(self):
        # The trap never empties (eta 0.8 -> 0.45): a fall in eta, but no free state.
        with tempfile.TemporaryDirectory() as d:
            src = os.path.join(d, "s.csv")
            self.synthetic(src, {"20": 120.0}, trapped=0.8, free=0.45, noise=0.02)
            p = run(THETAC, src, "--param", "tau")
            self.assertEqual(p.returncode, 0, p.stderr)
            r = list(csv.DictReader(p.stdout.splitlines()))[0]
            self.assertEqual(r["thetac_deg"], "")
            self.assertIn("no threshold in range", r["note"])
            self.assertIn("no threshold in range", p.stderr)

    def test_a_trap_mostly_empty_everywhere_has_no_threshold_with_trapped_min(self):
        with tempfile.TemporaryDirectory() as d:
            path, out = os.path.join(d, "s.csv"), os.path.join(d, "t.csv")
            # A filled fraction of 0.15 at narrow angles and 0 beyond: contrast
            # enough for the default rule, but never filled half the time.
            self.synthetic(path, {"20": 100.0}, trapped=0.15, free=0.0, noise=0.005)
            p = run(THETAC, path, "--param", "tau", "--out", out, "--bootstrap", "200")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertNotEqual(rows(out)[0]["thetac_deg"], "")
            p = run(THETAC, path, "--param", "tau", "--out", out, "--bootstrap", "200",
                    "--trapped-min", "0.5")
            self.assertEqual(p.returncode, 0, p.stderr)
            r = rows(out)[0]
            self.assertEqual(r["thetac_deg"], "")
            self.assertIn("no trapped plateau", r["note"])

    def test_end_filled_recovers_an_all_or_nothing_step(self):
        # Each run ends filled or empty (its filled_end, as plug_events.py --out writes it),
        # filled with probability 1 - (theta - 100) / 40 between 100 and 140 degrees: half at
        # 120. Its eta_mean says nothing of its end state (0.3 for every run).
        rng = random.Random(7)
        with tempfile.TemporaryDirectory() as d:
            src = os.path.join(d, "s.csv")
            with open(src, "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["run", "trap.theta", "seed", "eta_mean", "filled_end"])
                k = 0
                for theta in range(90, 155, 5):
                    p_fill = min(1.0, max(0.0, 1 - (theta - 100) / 40))
                    for s in range(40):
                        w.writerow([k, theta, s + 1, 0.3, str(rng.random() < p_fill).lower()])
                        k += 1
            p = run(THETAC, src, "--bootstrap", "0")
            self.assertEqual(p.returncode, 0, p.stderr)
            r = list(csv.DictReader(p.stdout.splitlines()))[0]
            half, lo, hi = (float(r[c]) for c in ("thetac_end_filled_deg", "thetac_end_filled_lo_deg",
                                                  "thetac_end_filled_hi_deg"))
            self.assertLess(abs(half - 120.0), 5.0, r)
            self.assertLess(lo, half)
            self.assertGreater(hi, half)
            self.assertLess(hi - lo, 25.0, r)
            # Without an end state (no filled_end, no series) the reading is left empty, said.
            with open(src) as f:
                text = f.read().replace(",filled_end", "").replace(",true", "").replace(",false", "")
            with open(src, "w") as f:
                f.write(text)
            p = run(THETAC, src, "--bootstrap", "0")
            r = list(csv.DictReader(p.stdout.splitlines()))[0]
            self.assertEqual(r["thetac_end_filled_deg"], "")
            self.assertIn("end state unknown", r["note"])

    def test_a_group_with_one_angle_is_refused_or_left_out(self):
        with tempfile.TemporaryDirectory() as d:
            src = os.path.join(d, "s.csv")
            self.synthetic(src, {"20": 120.0})
            with open(src, "a") as f:
                f.write("999,60,5,1,0.8\n")  # tau 5: one angle so far
            p = run(THETAC, src, "--param", "tau", "--bootstrap", "0")
            self.assertNotEqual(p.returncode, 0)
            self.assertIn("group 5: needs at least two angles", p.stderr)
            p = run(THETAC, src, "--param", "tau", "--bootstrap", "0", "--skip-short-groups")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual([r["value"] for r in csv.DictReader(p.stdout.splitlines())], ["20"])
            self.assertIn("group 5: fewer than two angles yet, left out", p.stderr)


if __name__ == "__main__":
    unittest.main()
