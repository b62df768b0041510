"""bench/run: runs the benchmark parts and writes docs/performance.md.

Each part writes DATA/PART.csv and DATA/PART.commands (the exact commands);
a part whose CSV exists is skipped unless --force names it, so a long
measurement can be resumed piece by piece."""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(__file__))
import accuracy  # noqa: E402
import effects  # noqa: E402
import kernels  # noqa: E402
import longrun  # noqa: E402
import port  # noqa: E402
import hotspots  # noqa: E402
import report  # noqa: E402
import report_util  # noqa: E402
import scaling  # noqa: E402
import speed  # noqa: E402
import turn_sweep  # noqa: E402
from common import read_csv, say, write_csv  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
PARTS = {
    "scaling": scaling.measure,
    "kernels": kernels.measure,
    "hotspots": hotspots.measure,
    "effects": effects.measure,
    "free_rod": accuracy.free_rod,
    "trap_accuracy": accuracy.trap,
    "long_run": longrun.long_run,
    "sweep": longrun.sweep,
    "sweep_full": longrun.sweep_full,
    **port.PARTS,
    "turn_sweep": turn_sweep.measure,
    **speed.PARTS,
}


def note_machine(data, part, started, load0):
    """One row per part run: when, and how loaded the machine was (others' jobs)."""
    path = os.path.join(data, "machine.csv")
    rows = read_csv(path) if os.path.exists(path) else []
    rows = [r for r in rows if r["part"] != part]
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    rows.append({"part": part, "started": started, "loadavg_start": f"{load0:.2f}",
                 "loadavg_end": f"{os.getloadavg()[0]:.2f}", "cpu": cpu, "cores": os.cpu_count(),
                 **report_util.software()})
    write_csv(path, rows)


class Context:
    def __init__(self, build, quick, tmp, baseline, data, base):
        self.build, self.quick, self._tmp, self.baseline, self.data = build, quick, tmp, baseline, data
        self.base = base
        self.log = []

    def bin(self, name):
        return os.path.join(self.build, "src" if name == "abrods" else "bench", name)

    def scene(self, name):
        return os.path.join(ROOT, "bench", "scenes", name)

    def tmp(self, name):
        return os.path.join(self._tmp, name)

    def run_abrods(self, flags):
        cmd = [self.bin("abrods"), "-q", *flags]
        self.log.append(" ".join(cmd))
        return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="tiny sizes into a temporary dir")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--baseline", default="/tmp/baseline/build",
                    help="build dir of the 2.4.1 baseline, commit 06ec24f (bench/README.md)")
    ap.add_argument("--base", default="/tmp/abrods-c553049/build",
                    help="build dir of the earlier v3 build the speed_* parts alternate with (bench/README.md)")
    ap.add_argument("--data", help="result directory [docs/data/bench]")
    ap.add_argument("--only", default="", help="comma-separated parts to run")
    ap.add_argument("--force", default="", help="comma-separated parts to run again")
    ap.add_argument("--no-report", action="store_true")
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="abrods-bench-")
    data = a.data or (os.path.join(tmp, "data") if a.quick else os.path.join(ROOT, "docs", "data", "bench"))
    only = [p for p in a.only.split(",") if p]
    force = [p for p in a.force.split(",") if p]
    try:
        for name, fn in PARTS.items():
            if only and name not in only:
                continue
            path = os.path.join(data, name + ".csv")
            if os.path.exists(path) and name not in force and not a.quick:
                say(f"{name}: {path} exists, skipped (--force {name} to redo)")
                continue
            ctx = Context(a.build, a.quick, tmp, a.baseline, data, a.base)
            load0 = os.getloadavg()[0]
            t0 = time.strftime("%Y-%m-%d %H:%M:%S")
            rows = fn(ctx)
            write_csv(path, rows)
            note_machine(data, name, t0, load0)
            with open(os.path.join(data, name + ".commands"), "w") as f:
                f.write("\n".join(c.replace(ROOT + "/", "") for c in ctx.log) + "\n")
            say(f"{name}: wrote {path}")
        if a.quick and shutil.which("lmp") and not only:
            # bench/peer installs LAMMPS itself; the quick test only runs it where it is.
            subprocess.run([os.path.join(ROOT, "bench", "peer"), "--quick", "--build", a.build], check=True)
        if not a.no_report:
            out = os.path.join(tmp, "performance.md") if a.quick else os.path.join(ROOT, "docs", "performance.md")
            report.write(data, out, quick=a.quick)
            say(f"wrote {out}")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
