"""Exports a scene with `abrods --export-lammps`, runs it with Debian's LAMMPS
(`lmp`) for a few hundred steps and checks that it runs and keeps every rod:
all beads still there, every rod still rigid and in the plane, its dipole
still along its axis, the rods propelled forward, the frozen beads unmoved.
check_lammps_filling.py runs a deck to its end.

usage: check_lammps_export.py ABRODS WORKDIR STEPS [abrods flags...]
Exit 77 (skipped) when lmp is not installed: `scripts/deps --test` installs it.
"""
import os
import shutil
import subprocess
import sys

import numpy as np

import lammps_frames as lf

lmp = lf.lammps_or_skip()

abrods, workdir, steps, flags = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]
shutil.rmtree(workdir, ignore_errors=True)
out = subprocess.run([abrods, "--export-lammps", workdir] + flags, check=True, capture_output=True,
                     text=True).stdout
print(out.strip())
rods_exported = int(out.split("data.abrods: ")[1].split()[0])
data, box = lf.read_data(os.path.join(workdir, "data.abrods"))
deck, dt, _, _ = lf.read_deck(os.path.join(workdir, "in.abrods"))
periodic = "boundary p p p" in deck
lx, ly = box["x"][1] - box["x"][0], box["y"][1] - box["y"][0]

# As exported: no bead of a rod inside a frozen bead or another rod's bead
# (a bead set in from one edge near a sharp corner can cross the next edge;
# a rod placed against the outline there blows up on the first step).
d0 = {"x": data[:, 2], "y": data[:, 3], "mol": data[:, 5], "type": data[:, 1]}
lo = np.array([box["x"][0], box["y"][0]])
rr0, rw0 = lf.overlaps(d0, lf.bead_diameters(deck), lo, np.array([lx, ly]), periodic)
deepest0 = max([0.0] + [float(o.max()) for o in (rr0, rw0) if len(o)])
failures0 = [f"beads overlap by {deepest0:g} mm as exported"] if deepest0 > 0.05 else []

run = subprocess.run([lmp, "-in", "in.abrods", "-var", "steps", str(steps), "-log", "log.lammps",
                      "-echo", "none", "-screen", "none"], cwd=workdir, timeout=100)
failures = failures0


def expect(ok, what):
    if not ok:
        failures.append(what)


expect(run.returncode == 0, f"lmp exited {run.returncode}; see {workdir}/log.lammps")
if run.returncode == 0:
    _, d = next(lf.frames(os.path.join(workdir, "final.dump")))
    n = len(d["id"])
    expect(n == len(data), f"{n} atoms at the end, {len(data)} exported")
    expect(np.array_equal(d["id"], data[:, 0]), "atom ids differ")
    mol = data[:, 5].astype(int)
    rods = sorted(set(mol[mol > 0]))
    x = d["x"] + d["ix"] * lx
    y = d["y"] + d["iy"] * ly
    x0, y0 = data[:, 2], data[:, 3]
    wall = mol == 0
    expect(np.allclose(x[wall], x0[wall]) and np.allclose(y[wall], y0[wall]), "frozen beads moved")
    expect(np.abs(d["z"]).max() < 1e-9, f"a bead left the plane (|z| {np.abs(d['z']).max():g})")
    forward, rigid_err, axis_err = [], 0.0, 0.0
    for m in rods:
        k = np.where(mol == m)[0]
        first, last = k[0], k[-1]
        e0 = np.array([data[first, 7], data[first, 8]])
        length0 = np.hypot(x0[last] - x0[first], y0[last] - y0[first])
        seg = np.array([x[last] - x[first], y[last] - y[first]])
        rigid_err = max(rigid_err, abs(np.linalg.norm(seg) - length0))
        e = np.array([d["mux"][first], d["muy"][first]])
        axis_err = max(axis_err, 1.0 - float(np.dot(seg / np.linalg.norm(seg), e)))
        com = np.array([x[k].mean() - x0[k].mean(), y[k].mean() - y0[k].mean()])
        forward.append(float(np.dot(com, e0)))
    expect(len(rods) == rods_exported, f"{len(rods)} rods in the data file, abrods exported {rods_exported}")
    expect(rigid_err < 1e-3, f"a rod changed length by {rigid_err:g} mm: not rigid")
    expect(axis_err < 1e-6, f"a dipole left its rod's axis (1 - cos = {axis_err:g})")
    # Free speed v (mm/s) from the deck's propulsion, t = steps dt: the mean
    # forward displacement is a sizeable part of v t (damping, noise, contacts
    # take some), and never backward.
    v_td = float(next(l.split()[3].split("*")[0] for l in deck.splitlines()
                      if l.startswith("variable fx_")))
    td = float(next(l.split()[8] for l in deck.splitlines() if "rigid/small" in l))
    vt = v_td * td * steps * dt
    mean_fwd = float(np.mean(forward))
    expect(mean_fwd > 0.4 * vt, f"rods moved {mean_fwd:g} mm forward on average, v t = {vt:g} mm")
    if not periodic:
        inside = ((d["x"] > box["x"][0]) & (d["x"] < box["x"][1]) & (d["y"] > box["y"][0]) &
                  (d["y"] < box["y"][1]))
        expect(inside.all(), "atoms outside the closed box")
    print(f"LAMMPS ran {steps} steps ({steps * dt:.3g} s): {len(rods)} rods kept, "
          f"{int(wall.sum())} frozen beads; mean forward {mean_fwd:.3g} mm of v t = {vt:.3g} mm; "
          f"rigidity error {rigid_err:.2g} mm")
for f_ in failures:
    print("FAIL:", f_)
sys.exit(1 if failures else 0)
