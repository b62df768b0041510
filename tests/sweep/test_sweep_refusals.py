#!/usr/bin/python3
"""abrods-sweep refuses bad input before any run starts: each case exits 2 with one line
naming what is wrong, writes no --out, makes no run and prints no traceback."""
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SWEEP = os.path.join(ROOT, "scripts", "abrods-sweep")
BINARY = os.environ.get("ABRODS_BIN", os.path.join(ROOT, "build", "src", "abrods"))
EXTRA = ["--", "--duration", "2", "--dt", "0.02"]


class Refused(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.d = self.tmp.name
        self.out = os.path.join(self.d, "s.csv")

    def tearDown(self):
        self.tmp.cleanup()

    def sweep(self, *args, out=None, extra=EXTRA):
        cmd = [sys.executable, SWEEP, "--binary", BINARY, "--quiet", "--jobs", "2",
               "--out", out or self.out, *args, *extra]
        return subprocess.run(cmd, capture_output=True, text=True, timeout=60)

    def assert_refused(self, p, *named):
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertNotIn("Traceback", p.stderr)
        lines = p.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, p.stderr)
        for text in named:
            self.assertIn(text, lines[0])
        self.assertFalse(os.path.exists(self.out))

    def assert_no_run_started(self, workdir):
        made = os.listdir(workdir) if os.path.isdir(workdir) else []
        self.assertEqual([n for n in made if n.endswith((".csv", ".lock", ".ckpt"))], [])

    def test_an_unknown_grid_key_fails_before_any_run(self):
        # The good point comes first: it must not run before the bad one is found.
        p = self.sweep("--grid", "trap.theta=90", "--grid", "trap.thetaa=1,2")
        self.assert_refused(p, "trap.thetaa")
        self.assert_no_run_started(self.out + ".d")

    def test_a_grid_value_out_of_range_fails_before_any_run(self):
        p = self.sweep("--grid", "trap.theta=90,100,400")
        self.assert_refused(p, "trap.theta=400", "trap.theta")
        self.assert_no_run_started(self.out + ".d")

    def test_a_bad_value_at_one_point_of_two_keys_is_named(self):
        p = self.sweep("--grid", "trap.theta=90", "--grid", "tau=5,-1")
        self.assert_refused(p, "tau=-1")

    def test_a_key_given_twice_in_grid_is_refused(self):
        p = self.sweep("--grid", "trap.theta=90", "--grid", "trap.theta=100")
        self.assert_refused(p, "trap.theta", "twice")
        p = self.sweep("--grid", "trap.theta=90", "--grid", " trap.theta =100")
        self.assert_refused(p, "twice")

    def test_an_out_in_a_missing_directory_is_refused_first(self):
        out = os.path.join(self.d, "no-such-dir", "s.csv")
        p = self.sweep("--grid", "trap.theta=90", "--workdir", os.path.join(self.d, "w"), out=out)
        self.assert_refused(p, "--out", "no-such-dir")
        self.assertFalse(os.path.exists(os.path.join(self.d, "w")))

    def test_an_unwritable_out_is_refused_first(self):
        # /proc takes no new file, even from root (whom file modes do not stop).
        p = self.sweep("--grid", "trap.theta=90", "--workdir", os.path.join(self.d, "w"),
                       out="/proc/abrods-sweep.csv")
        self.assert_refused(p, "--out", "/proc")
        self.assertFalse(os.path.exists(os.path.join(self.d, "w")))

    def test_an_out_that_is_a_directory_is_refused(self):
        p = self.sweep("--grid", "trap.theta=90", out=self.d)
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn("--out", p.stderr)
        self.assertNotIn("Traceback", p.stderr)

    def test_an_unwritable_workdir_is_refused_first(self):
        p = self.sweep("--grid", "trap.theta=90", "--workdir", "/proc/abrods-sweep.d")
        self.assert_refused(p, "--workdir", "/proc")
        # A workdir under a regular file cannot be made either.
        blocker = os.path.join(self.d, "file")
        open(blocker, "w").close()
        p = self.sweep("--grid", "trap.theta=90", "--workdir", os.path.join(blocker, "w"))
        self.assert_refused(p, "--workdir", "not a directory")

    def test_bad_flags_after_the_separator_are_refused_without_traceback(self):
        p = self.sweep("--grid", "trap.theta=90", extra=["--", "--duration", "2", "--no-such-key", "1"])
        self.assert_refused(p, "no-such-key")

    def test_a_merge_of_a_file_that_is_not_a_part_is_refused(self):
        bad = os.path.join(self.d, "bad.csv")
        with open(bad, "w") as f:
            f.write("a,b\n1,2\n")
        p = subprocess.run([sys.executable, SWEEP, "--merge", bad, "--out", self.out],
                           capture_output=True, text=True)
        self.assert_refused(p, "bad.csv", "run")

    def test_a_good_sweep_still_runs_after_its_checks(self):
        p = self.sweep("--grid", "trap.theta=90,100")
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(self.out) as f:
            self.assertEqual(len(f.read().strip().splitlines()), 3)


if __name__ == "__main__":
    unittest.main()
