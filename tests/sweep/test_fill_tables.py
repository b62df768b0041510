#!/usr/bin/python3
"""fill_tables.py's page handling (a block found in whichever page holds it, a cell kept inline)
and docs/results.md's cells, on small hand-made CSVs whose answers are known."""
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXP = os.path.join(ROOT, "bench", "experiments")
sys.path.insert(0, EXP)

import fill_tables  # noqa: E402


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)
    return path


class Pages(unittest.TestCase):
    def test_a_block_is_refilled_on_lines_of_its_own_and_a_cell_inline(self):
        text = "a\n<!-- T -->\nold\n<!-- /T -->\nx <!-- C -->1<!-- /C --> y\n"
        text = fill_tables.filled(text, "T", "| new |")
        self.assertEqual(text, "a\n<!-- T -->\n| new |\n<!-- /T -->\nx <!-- C -->1<!-- /C --> y\n")
        self.assertEqual(fill_tables.filled(text, "C", "2.5°"),
                         "a\n<!-- T -->\n| new |\n<!-- /T -->\nx <!-- C -->2.5°<!-- /C --> y\n")
        with self.assertRaises(SystemExit) as e:
            fill_tables.filled(text, "C", "two\nlines")
        self.assertIn("C is a cell", str(e.exception.code))

    def test_each_block_is_found_in_the_one_page_that_holds_it(self):
        texts = {"docs/a.md": "<!-- A -->\n<!-- /A -->\n", "docs/experiments/b.md": "<!-- B -->x<!-- /B -->",
                 "docs/c.md": "<!-- A2 -->\n<!-- /A2 -->\n"}
        self.assertEqual(fill_tables.located(["A", "B"], texts), {"A": "docs/a.md", "B": "docs/experiments/b.md"})
        for name, count in (("D", "0 pages"), ("E", "2 pages")):
            texts["docs/d.md"] = "<!-- E -->\n<!-- /E -->\n"
            texts["docs/e.md"] = "<!-- E -->\n<!-- /E -->\n"
            with self.assertRaises(SystemExit) as e:
                fill_tables.located([name], texts)
            self.assertIn(count, str(e.exception.code))

    def test_the_index_lists_each_pages_blocks_once_and_not_a_marker_quoted_in_prose(self):
        texts = {"docs/experiments/x.md": "`<!-- NAME -->`\n<!-- P -->\n<!-- /P -->\n<!-- Q -->1<!-- /Q --> "
                 "<!-- Q -->1<!-- /Q -->", "docs/results.md": "<!-- R -->2<!-- /R -->"}
        self.assertEqual(fill_tables.block_index(texts).splitlines()[2:],
                         ["| [x.md](x.md) | P, Q |", "| [results.md](../results.md) | R |"])


class Cells(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.d = self.dir.name

    def tearDown(self):
        self.dir.cleanup()

    def cell(self, *args):
        p = subprocess.run([sys.executable, os.path.join(EXP, "fill_tables.py"), "--cell", *args],
                           capture_output=True, text=True, cwd=ROOT)
        self.assertEqual(p.returncode, 0, p.stderr)
        return p.stdout.strip()

    def test_the_runs_ending_filled_their_step_and_pooled_count(self):
        rows = ["epsilon,trap.theta,seed,filled_end,fills,escapes"]
        ends = {"120": "ttt", "125": "ttf", "130": "tff", "135": "fff"}
        rows += [f"0.7,{t},{s + 1},{'true' if c == 't' else 'false'},{s + 1},{s}"
                 for t, cs in ends.items() for s, c in enumerate(cs)]
        rows += ["0.9,120,1,false,0,0", "0.9,130,1,false,1,1"]
        events = write(f"{self.d}/events.csv", "\n".join(rows) + "\n")
        self.assertEqual(self.cell("ended", events, "epsilon=0.7"), "3/3, 2/3, 1/3, 0/3 at 120–135°")
        self.assertEqual(self.cell("step", events, "epsilon=0.7"), "125–130°")
        self.assertEqual(self.cell("fills", events, "epsilon=0.7"),
                         "6, 6, 6, 6 fills; 3, 3, 3, 3 escapes at 120–135°")
        # 0 of 2: the Wilson interval's upper end is z² / (n + z²) = 3.84 / 5.84.
        self.assertEqual(self.cell("ended-pooled", events, "epsilon=0.9"), "0/2 [0.00, 0.66] at 120–130°")

    def test_the_eta_above_one_tenth_count_reads_each_runs_summary(self):
        work = f"{self.d}/w.d"
        for t, etas in (("115", (0.5, 0.2)), ("130", (0.12, 0.08))):
            for s, eta in enumerate(etas, 1):
                write(f"{work}/trap.theta={t},seed={s}.csv", f"run,trap.theta,seed,eta_mean\n0,{t},{s},{eta}\n")
        write(f"{work}/trap.theta=115,seed=1.ts.csv", "not a summary\n")
        self.assertEqual(self.cell("eta01", work), "2/2, 1/2 at 115–130°")

    def test_a_threshold_its_interval_and_plateaus_rounded_halves_up(self):
        table = write(f"{self.d}/t.csv",
                      "param,value,thetac_deg,thetac_lo_deg,thetac_hi_deg,eta_trapped,eta_free,seeds,"
                      "thetac_half_deg,thetac_half_lo_deg,thetac_half_hi_deg,note\n"
                      "epsilon,0.7,124.55,119.761,127.563,0.835125,0.00577178,8,131.25,125.652,134.629,\n"
                      "epsilon,0.9,,,,0.03,0.008,8,,,,no threshold in range: plateaus differ\n")
        self.assertEqual(self.cell("thetac", table, "0.7", "plateau"), "124.6°")
        self.assertEqual(self.cell("thetac", table, "0.7", "eta01"), "131.3°")
        self.assertEqual(self.cell("thetac", table, "0.7", "eta01", "interval"), "[125.7, 134.6]")
        self.assertEqual(self.cell("thetac", table, "0.9", "plateau"),
                         "none in range (no threshold in range: plateaus differ)")
        self.assertEqual(self.cell("plateaus", table, "0.7"), "trapped 0.835, free 0.0058")
        p = subprocess.run([sys.executable, os.path.join(EXP, "fill_tables.py"), "--cell", "thetac", table, "0.7",
                            "end"], capture_output=True, text=True, cwd=ROOT)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("no column thetac_end_filled_deg", p.stderr)
        ended = write(f"{self.d}/e.csv", "param,value,thetac_deg,thetac_lo_deg,thetac_hi_deg,thetac_end_filled_deg,"
                                         "thetac_end_filled_lo_deg,thetac_end_filled_hi_deg,note\n"
                                         "epsilon,0.7,127.918,125.953,130.282,131.667,127.5,134.95,\n")
        self.assertEqual(self.cell("thetac", ended, "0.7", "end"), "131.7°")
        self.assertEqual(self.cell("thetac", ended, "0.7", "end", "interval"), "[127.5, 135.0]")
        self.assertEqual(self.cell("seeds", table, "0.9"), "8")

    def test_stationarity_purity_and_order(self):
        points = write(f"{self.d}/p.csv", "workdir,trap.theta,runs,z,stationary\nw,60,8,0.5,true\nw,80,8,3.1,false\n")
        self.assertEqual(self.cell("stationary", points),
                         "1 of 2; not 80° (z 3.1)")
        purity = write(f"{self.d}/u.csv", "B.tau,purity,purity_se,purity_drift,purity_drift_se,"
                                          "purity_drift_within_error\n0.2,0.8174,0.018,-0.0375,0.0112,false\n")
        self.assertEqual(self.cell("purity", purity, "B.tau", "0.2"), "0.817 ± 0.018, still falling (-0.038 ± 0.011)")
        ros = write(f"{self.d}/r.csv", "checkpoint,trap_theta_deg,in_rosettes,polar_apex\n"
                                       "b.d/x1.ckpt,60.0,0.01,0.9\nb.d/x2.ckpt,60.0,0.03,0.8\n"
                                       "b.d/x3.ckpt,80.0,0.5,0.7\nc.d/x.ckpt,60.0,0.9,0.1\n")
        self.assertEqual(self.cell("order", ros, "b.d", "60,80"), "2.0–50.0 % of rods in fans, polar order 0.70–0.85")


if __name__ == "__main__":
    unittest.main()
