"""Reads abrods' extended XYZ with ASE (a third-party reader) and checks it
against the values the run itself reported (xyz_reference).

usage: check_xyz_ase.py XYZ_REFERENCE_EXE WORKDIR FRAMES [abrods flags...]
FRAMES is the number of frames the flags must produce. Exit 77 (skipped)
when ASE is not installed: `scripts/deps --test` installs python3-ase.
"""
import sys

try:
    import ase.io
except ImportError:
    print("SKIPPED: ASE is not installed (python3-ase; `bash scripts/deps --test` installs it)")
    sys.exit(77)
import numpy as np

import reference_run  # noqa: E402

xyz, frames_expected, r = reference_run.run("--output.snapshot", "traj.xyz")
box_type, lx, ly, time, n, names = r.box_type, r.lx, r.ly, r.time, len(r.rows), r.names
ref = np.array([[float(x) for x in row] for row in r.rows])

frames = ase.io.read(xyz, index=":", format="extxyz")
failures = []


def expect(ok, what):
    if not ok:
        failures.append(what)


expect(len(frames) == frames_expected, f"{len(frames)} frames, expected {frames_expected}")
last = frames[-1]
expect(len(last) == n, f"{len(last)} rods in the last frame, the run has {n}")
expect(abs(last.info["Time"] - time) < 1e-9, f"Time {last.info['Time']}, the run ended at {time}")
expect(np.allclose(np.diag(last.cell)[:2], [lx, ly], rtol=1e-8), f"cell {last.cell}, box {lx} x {ly}")
expect(list(last.pbc[:2]) == [box_type == "periodic"] * 2, f"pbc {last.pbc} for a {box_type} box")
expect(list(last.arrays["type"]) == names, "species names differ")

pos = last.positions
expect(np.allclose(pos[:, :2], ref[:, 0:2], atol=1e-6), "positions differ")
expect(np.allclose(pos[:, 2], 0.0), "z is not 0")
angle = ref[:, 2]
q = last.arrays["orientation"]  # x y z w, a rotation by `angle` about z
expect(np.allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-6), "quaternions are not unit")
# q and -q are the same rotation: compare the rotation angle 2 atan2(z, w).
dq = np.angle(np.exp(1j * (2 * np.arctan2(q[:, 2], q[:, 3]) - angle)))
expect(np.allclose(q[:, :2], 0.0) and np.all(np.abs(dq) < 1e-6), "quaternions do not match angles")
d = last.arrays["dipole"]
expect(np.allclose(d[:, :2], np.c_[np.cos(angle), np.sin(angle)], atol=1e-6), "dipoles differ")
expect(np.allclose(last.arrays["velo"][:, :2], ref[:, 3:5], atol=1e-6), "velocities differ")
expect(np.array_equal(last.arrays["image"], ref[:, 5:7].astype(int)), "image counts differ")
if box_type == "periodic":
    inside = (pos[:, 0] >= 0) & (pos[:, 0] <= lx) & (pos[:, 1] >= 0) & (pos[:, 1] <= ly)
    expect(inside.all(), "wrapped positions outside the periodic cell")

species = sorted(set(names))
print(f"ASE read {len(frames)} frames of {n} rods ({', '.join(species)}), {box_type} box "
      f"{lx:g} x {ly:g} cm at t = {time:g} s")
for f_ in failures:
    print("FAIL:", f_)
sys.exit(1 if failures else 0)
