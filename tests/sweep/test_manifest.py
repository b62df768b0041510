#!/usr/bin/python3
"""An experiment's manifest: `abrods-sweep run` runs its sweep sharded and resumable,
`abrods-report` fills its tables into a docs page and `--check` finds a block out of date; a
manifest with an unknown key, or naming a sweep it lacks, is refused naming both."""
import csv
import os
import subprocess
import sys
import tempfile
import textwrap
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SWEEP = os.path.join(ROOT, "scripts", "abrods-sweep")
REPORT = os.path.join(ROOT, "scripts", "abrods-report")
BINARY = os.environ.get("ABRODS_BIN", os.path.join(ROOT, "build", "src", "abrods"))
SUMMARIZE = os.path.join(ROOT, "bench", "experiments", "summarize_points.py")

MANIFEST = f"""
question = "Does a narrow trap fill in two seconds?"

[[sweep]]
name = "tiny"
grid = {{ "trap.theta" = [40, 100] }}
seeds = 2
shards = 2
duration = 2
flags = ["--dt", "0.02"]

[[table]]
marker = "TINYTABLE"
claim = "eta per point"
command = ["{{py}}", "{SUMMARIZE}", "{{workdir:tiny}}", "--columns", "eta_mean"]
"""


def run(*args, cwd=None):
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, cwd=cwd, timeout=300)


class Manifest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = self.tmp.name
        os.makedirs(os.path.join(self.root, "experiments"))
        os.makedirs(os.path.join(self.root, "docs", "experiments"))
        self.manifest = self.write("experiments/tiny.toml", MANIFEST)
        self.page = self.write("docs/experiments/tiny.md",
                               "# tiny\n\n<!-- TINYTABLE -->\nnot yet made\n<!-- /TINYTABLE -->\n")

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, rel, text):
        path = os.path.join(self.root, rel)
        with open(path, "w") as f:
            f.write(textwrap.dedent(text))
        return path

    def sweep(self, *args):
        return run(SWEEP, "run", self.manifest, "--binary", BINARY, "--quiet", "--jobs", "2", *args)

    def test_run_then_report_then_check(self):
        work = os.path.join(self.root, "docs", "data", "sweeps", "tiny.d")
        p = self.sweep("--shards", "0-0")  # the first seed of each point: collected so far
        self.assertEqual(p.returncode, 0, p.stderr)
        merged = os.path.join(self.root, "docs", "data", "sweeps", "tiny.csv")
        with open(merged) as f:
            self.assertEqual([r["seed"] for r in csv.DictReader(f)], ["1", "1"])
        p = self.sweep()
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(merged) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([(r["trap.theta"], r["seed"]) for r in rows],
                         [("40", "1"), ("40", "2"), ("100", "1"), ("100", "2")])
        made = {n: os.stat(os.path.join(work, n)).st_mtime_ns for n in os.listdir(work)}
        p = self.sweep()  # resumes: every run is kept, none made again
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual({n: os.stat(os.path.join(work, n)).st_mtime_ns for n in os.listdir(work)}, made)
        self.assertFalse([n for n in os.listdir(os.path.dirname(merged)) if ".part" in n])
        p = self.sweep("--status")
        self.assertIn("2 of 2 runs finished", p.stdout)

        p = run(REPORT, "--check", self.manifest)
        self.assertEqual(p.returncode, 1)
        self.assertIn("TINYTABLE in docs/experiments/tiny.md differs", p.stderr)
        p = run(REPORT, self.manifest)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(self.page) as f:
            text = f.read()
        self.assertIn("| workdir | point | θ | seeds | eta_mean |", text)
        self.assertIn("| tiny.d | - | 40° | 2 |", text)
        self.assertTrue(text.startswith("# tiny\n\n<!-- TINYTABLE -->\n"))
        p = run(REPORT, "--check", self.manifest)
        self.assertEqual(p.returncode, 0, p.stderr)
        # A block edited by hand is out of date again.
        with open(self.page, "w") as f:
            f.write(text.replace("| tiny.d |", "| edited |", 1))
        self.assertEqual(run(REPORT, "--check", self.manifest).returncode, 1)

    def test_a_manifest_reads_the_sweeps_of_those_it_uses(self):
        self.write("experiments/reader.toml", f"""
            question = "The tiny sweep's eta, read by another experiment"
            uses = ["tiny"]

            [[table]]
            marker = "READERTABLE"
            claim = "eta per point"
            command = ["{{py}}", "{SUMMARIZE}", "{{workdir:tiny}}", "--columns", "eta_mean"]
            """)
        reader = os.path.join(self.root, "experiments", "reader.toml")
        p = run(REPORT, "--list", reader)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("sweep tiny", p.stdout)
        # It runs no sweep of its own: the one it uses is run by its own manifest.
        p = run(SWEEP, "run", reader, "--binary", BINARY, "--quiet", "--sweep", "tiny")
        self.assertEqual(p.returncode, 2)
        self.assertIn("defines no such sweep", p.stderr)
        self.write("experiments/tiny.toml", MANIFEST.replace('question =', 'uses = ["reader"]\nquestion ='))
        p = run(REPORT, "--list", reader)
        self.assertEqual(p.returncode, 2)
        self.assertIn("uses it back", p.stderr)

    def test_a_table_before_its_sweep_has_runs_says_so(self):
        p = run(REPORT, self.manifest)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(self.page) as f:
            self.assertIn("_No run of this sweep has finished yet._", f.read())

    def test_a_marker_in_no_page_is_refused(self):
        self.write("docs/experiments/tiny.md", "# tiny\n")
        p = run(REPORT, "--check", self.manifest)
        self.assertEqual(p.returncode, 1)
        self.assertIn("TINYTABLE", p.stderr)
        self.assertIn("no page under docs/", p.stderr)

    def test_bad_manifests_are_refused_naming_the_key(self):
        cases = {
            "question = 'q'\nsweeps = []\n": "unknown key sweeps",
            "[[sweep]]\nname = 'a'\n": "no 'question'",
            MANIFEST.replace('"{workdir:tiny}"', '"{workdir:other}"'): "names sweep 'other'",
            MANIFEST.replace("seeds = 2", "seeds = 'two'"): "'seeds' must be int",
            MANIFEST.replace("duration = 2", "duration = 0"): "duration > 0",
            "question = \n": "not TOML",
        }
        for text, message in cases.items():
            self.write("experiments/tiny.toml", text)
            for cmd in ([REPORT, "--check", self.manifest], [SWEEP, "run", self.manifest]):
                p = run(*cmd)
                self.assertEqual(p.returncode, 2, (text, p.stderr))
                self.assertIn(message, p.stderr)
                self.assertIn("tiny.toml", p.stderr)
                self.assertNotIn("Traceback", p.stderr)


if __name__ == "__main__":
    unittest.main()
