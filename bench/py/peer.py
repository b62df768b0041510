"""LAMMPS vs abrods, cost per rod-step, same rods/box/density (bench/peer).

The LAMMPS model is the one the issue measured: each rod a rigid body of
beads (fix rigid/small ... langevin), WCA repulsion between beads of other
rods, propulsion by fix addforce along the per-atom dipole that the rigid
body carries round, fix enforce2d, dt 0.005 (LJ units). Lengths in mm: four
beads of diameter 1.1 spaced to a 4.5 mm rod, in the square periodic box
that gives area fraction phi with abrods' rod area (3.2625 mm^2). Rods start
one per lattice cell at random orientation (no overlaps at phi <= 0.1).
abrods runs bench-step on the same N and box. Both report CPU time of the
steps only (LAMMPS: its 'Loop time' x its '% CPU use'; abrods: getrusage),
alternating."""
import argparse
import math
import os
import random
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
from common import csv_rows, median, side_for, write_csv  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BEADS = [-1.7, -0.5667, 0.5667, 1.7]  # mm along the axis
SIGMA = 1.1

DECK = """# abrods bench/peer: active rods as rigid bead chains (see bench/py/peer.py)
units lj
dimension 2
atom_style hybrid dipole molecular
boundary p p p
read_data {data}
mass * 1.0
pair_style lj/cut {cut:.5f}
pair_coeff * * 1.0 {sigma} {cut:.5f}
pair_modify shift yes
neighbor 0.3 bin
comm_modify cutoff 6.0  # a rigid body reaches 4.5 mm + a bead across the seam
neigh_modify exclude molecule/intra all
compute mu all property/atom mux muy
variable fx atom 2.0*c_mu[1]
variable fy atom 2.0*c_mu[2]
fix move all rigid/small molecule langevin 0.1 0.1 1.0 {seed}
fix push all addforce v_fx v_fy 0.0
fix flat all enforce2d
timestep 0.005
thermo {steps}
run {warm}
run {steps}
"""


def write_data(path, n, phi, seed):
    side = 10.0 * side_for(n, phi)  # mm
    cells = math.ceil(math.sqrt(n))
    cell = side / cells
    assert cell > 4.5, "cells too small for one rod each"  # a rod spans 4.5 mm bead edge to edge
    rng = random.Random(seed)
    sites = rng.sample(range(cells * cells), n)
    lines = []
    for m, s in enumerate(sites):
        cx, cy = (s % cells + 0.5) * cell, (s // cells + 0.5) * cell
        a = rng.uniform(-math.pi, math.pi)
        ex, ey = math.cos(a), math.sin(a)
        for k, u in enumerate(BEADS):
            i = 4 * m + k + 1
            lines.append(f"{i} 1 {cx + u * ex:.5f} {cy + u * ey:.5f} 0 0 {ex:.6f} {ey:.6f} 0 {m + 1}")
    with open(path, "w") as f:
        f.write(f"abrods peer rods\n\n{4 * n} atoms\n1 atom types\n\n0 {side:.5f} xlo xhi\n"
                f"0 {side:.5f} ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # hybrid\n\n")
        f.write("\n".join(lines) + "\n")


def lammps(n, phi, steps, tmp, seed=1):
    data, deck = os.path.join(tmp, f"rods{n}.data"), os.path.join(tmp, f"rods{n}.in")
    write_data(data, n, phi, seed)
    with open(deck, "w") as f:
        f.write(DECK.format(data=data, cut=SIGMA * 2 ** (1 / 6), sigma=SIGMA, seed=seed,
                            steps=steps, warm=max(10, steps // 5)))
    cmd = ["lmp", "-in", deck, "-log", os.path.join(tmp, "log.lammps")]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True, cwd=tmp).stdout
    loops = re.findall(r"Loop time of ([\d.eE+-]+) on 1 procs for (\d+) steps", out)
    # The loop time is wall time; LAMMPS also prints the share of it the CPU
    # gave the process, so both sides report CPU time of the steps alone.
    cpu = re.findall(r"([\d.]+)% CPU use", out)
    t, s = float(loops[-1][0]) * float(cpu[-1]) / 100.0, int(loops[-1][1])
    return 1e9 * t / (s * n), " ".join(cmd)


def abrods(build, n, phi, steps):
    cmd = [os.path.join(build, "bench", "bench-step"), "-c", os.path.join(ROOT, "bench", "scenes", "bulk.ini"),
           "--threads", "1", "--count", str(n), "--box.side", f"{side_for(n, phi):.4f}", "--bench.header", "1",
           "--bench.warmup", "1", "--bench.measure", f"{steps * 0.01:g}"]
    row = csv_rows(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)[0]
    return float(row["ns_cpu_per_rod_step"]), " ".join(cmd).replace(ROOT + "/", "")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "data", "bench", "peer.csv"))
    a = ap.parse_args()
    ns = [100, 300] if a.quick else [1000, 10000]
    rounds = 1 if a.quick else 2
    phi = 0.1
    rows, cmds = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for n in ns:
            steps = max(50, int((2e4 if a.quick else 2e6) / n))
            lam, ab = [], []
            load = f"{os.getloadavg()[0]:.2f}"
            for r in range(rounds):
                x, c1 = lammps(n, phi, steps, tmp)
                y, c2 = abrods(a.build, n, phi, steps)
                lam.append(x)
                ab.append(y)
            cmds += [c1.replace(tmp, "$TMP"), c2]
            row = {"n": n, "phi": phi, "lammps_ns_cpu_per_rod_step": f"{median(lam):.1f}",
                   "abrods_ns_cpu_per_rod_step": f"{median(ab):.1f}",
                   "abrods_speedup": f"{median(lam) / median(ab):.3f}", "rounds": rounds, "steps": steps, "load1_before": load}
            print(row, flush=True)
            rows.append(row)
        if not a.quick:
            with open(os.path.join(tmp, f"rods{ns[0]}.in")) as f:
                deck = f.read()
    if a.quick:
        return
    write_csv(a.out, rows)
    with open(a.out.replace(".csv", ".commands"), "w") as f:
        f.write("\n".join(cmds) + "\n")
    with open(a.out.replace(".csv", ".in"), "w") as f:
        f.write(deck)


if __name__ == "__main__":
    main()
