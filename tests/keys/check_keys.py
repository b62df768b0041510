#!/usr/bin/python3
"""The key tables, checked through the binary: every key listed by
--list-keys --format json is accepted at its default, refused (exit 2, one
line naming it) just outside its range or with a word that is no choice, and
docs/keys.md is exactly what --list-keys --format markdown prints."""
import json
import os
import subprocess
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BINARY = os.environ.get("ABRODS_BIN", os.path.join(ROOT, "build", "src", "abrods"))


def abrods(*args):
    # A key may be given once: a zero duration unless the caller gives one.
    duration = [] if "--duration" in args else ["--duration", "0"]
    p = subprocess.run([BINARY, "-q", *duration, *args], capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def keys():
    p = subprocess.run([BINARY, "--list-keys", "--format", "json"], capture_output=True, text=True,
                       check=True)
    return json.loads(p.stdout)


class KeyTables(unittest.TestCase):
    def test_every_key_is_described(self):
        ks = keys()
        names = [(k["scope"], k["name"]) for k in ks]
        self.assertEqual(len(names), len(set(names)))
        self.assertGreater(len(ks), 50)
        for k in ks:
            self.assertTrue(k["help"], k["name"])
            self.assertIn(k["type"], ["number", "integer", "flag", "text", "choice"])
            if k["type"] == "choice":
                self.assertIn(k["default"], k["choices"], k["name"])

    def test_every_default_is_accepted(self):
        for k in keys():
            if k["default"] is None or k["name"] in ("duration",):
                continue
            code, out = abrods(f"--{k['name']}", k["default"])
            self.assertEqual(code, 0, f"--{k['name']} {k['default']}: {out}")

    def test_outside_the_range_is_refused_naming_the_key(self):
        tried = 0
        for k in keys():
            bad = []
            if "min" in k:
                bad.append(k["min"] if k["min_open"] else k["min"] - 1)
            if "max" in k:
                bad.append(k["max"] if k["max_open"] else k["max"] * 2 + 1)
            if k["type"] == "choice":
                bad.append("no-such-choice")
            if k["type"] in ("number", "integer"):
                bad.append("nonsense")
            for v in bad:
                text = str(int(v)) if k["type"] == "integer" and not isinstance(v, str) else str(v)
                code, out = abrods(f"--{k['name']}", text)
                self.assertEqual(code, 2, f"--{k['name']} {text}: {out}")
                self.assertIn(f"--{k['name']}", out)
                self.assertEqual(out.count("\n"), 1, out)
                tried += 1
        self.assertGreater(tried, 100)

    def test_docs_key_table_is_generated(self):
        p = subprocess.run([BINARY, "--list-keys", "--format", "markdown"], capture_output=True,
                           text=True, check=True)
        with open(os.path.join(ROOT, "docs", "keys.md")) as f:
            self.assertEqual(f.read(), p.stdout,
                             "docs/keys.md is stale: build/src/abrods --list-keys --format "
                             "markdown > docs/keys.md")

    def test_species_keys_take_a_species_prefix(self):
        code, out = abrods("--species", "A,B", "--B.tau", "0")
        self.assertEqual(code, 2)
        self.assertIn("--B.tau", out)
        code, out = abrods("--species", "A,trap")
        self.assertEqual(code, 2)
        self.assertIn("--species", out)


    def test_the_printed_scene_reads_back_to_the_same_run(self):
        import tempfile
        keys = ["--species", "A,RT", "--RT.count", "40", "--A.epsilon", "0.3",
                "--A.kick-persistence", "friction", "--RT.run-time", "2", "--trap.theta", "75",
                "--box.type", "square", "--contact.hertz", "100", "--seed", "7"]
        first = subprocess.run([BINARY, "--print-scene", *keys], capture_output=True, text=True)
        self.assertEqual(first.returncode, 0, first.stderr)
        with tempfile.TemporaryDirectory() as d:
            ini = os.path.join(d, "s.ini")
            with open(ini, "w") as f:
                f.write(first.stdout)
            again = subprocess.run([BINARY, "--print-scene", "--config", ini], capture_output=True,
                                   text=True)
            self.assertEqual(again.returncode, 0, again.stderr)
            self.assertEqual(again.stdout, first.stdout)
            a, b = os.path.join(d, "a.csv"), os.path.join(d, "b.csv")
            self.assertEqual(abrods("--duration", "3", *keys, "--output.timeseries", a)[0], 0)
            self.assertEqual(abrods("--config", ini, "--duration", "3", "--output.timeseries", b)[0],
                             0)
            with open(a) as fa, open(b) as fb:
                self.assertEqual(fa.read(), fb.read())

if __name__ == "__main__":
    unittest.main()
