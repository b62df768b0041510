"""Reads abrods' GSD trajectory with gsd.hoomd (Debian's python3-gsd, a
third-party reader) and checks every field of its last frame against the
values the run itself reported (xyz_reference), and the type shapes against
the rods' outlines.

usage: check_gsd.py XYZ_REFERENCE_EXE WORKDIR FRAMES [abrods flags...]
FRAMES is the number of frames the flags must produce. Exit 77 (skipped)
when python3-gsd is not installed: `scripts/deps --test` installs it.
"""
import json
import math
import sys

try:
    import gsd.hoomd
except ImportError:
    print("SKIPPED: gsd is not installed (python3-gsd; `bash scripts/deps --test` installs it)")
    sys.exit(77)
import numpy as np

import reference_run  # noqa: E402

path, frames_expected, r = reference_run.run("--output.gsd", "traj.gsd")
box_type, lx, ly, time, n, names = r.box_type, r.lx, r.ly, r.time, len(r.rows), r.names
x = np.array([[float(v) for v in row[:5]] for row in r.rows]).reshape(-1, 5)  # x y angle vx vy
image = np.array([[int(v) for v in row[5:7]] for row in r.rows]).reshape(-1, 2)

fail = []
with gsd.hoomd.open(path, "rb") as traj:
    if len(traj) != frames_expected:
        fail.append(f"{len(traj)} frames, expected {frames_expected}")
    fr = traj[-1]
    if fr.configuration.dimensions != 2:
        fail.append(f"dimensions {fr.configuration.dimensions}")
    if not np.allclose(fr.configuration.box[:2], [lx, ly], rtol=1e-6):
        fail.append(f"box {fr.configuration.box} vs {lx} {ly}")
    if fr.particles.N != n:
        fail.append(f"N {fr.particles.N} vs {n}")
    types = list(fr.particles.types)
    got_names = [types[t] for t in fr.particles.typeid]
    if got_names != names:
        fail.append("type names per rod differ")
    shift = np.zeros(2) if box_type == "circle" else -0.5 * np.array([lx, ly])
    if not np.allclose(fr.particles.position[:, :2], x[:, :2] + shift, atol=2e-6):
        fail.append("positions differ")
    if not np.allclose(fr.particles.position[:, 2], 0.0):
        fail.append("z is not 0")
    q = fr.particles.orientation
    want_q = np.stack([np.cos(x[:, 2] / 2), 0 * x[:, 2], 0 * x[:, 2], np.sin(x[:, 2] / 2)], axis=1)
    if not np.allclose(q, want_q, atol=2e-6):
        fail.append("orientations differ")
    if not np.allclose(fr.particles.velocity[:, :2], x[:, 3:5], atol=2e-6):
        fail.append("velocities differ")
    if not (fr.particles.image[:, :2] == image).all():
        fail.append("image counters differ")
    if fr.log.get("abrods/time") is None or not math.isclose(float(fr.log["abrods/time"][0]), time):
        fail.append(f"log/abrods/time {fr.log.get('abrods/time')} vs {time}")
    for name, shape in zip(types, fr.particles.type_shapes):
        if isinstance(shape, str):
            shape = json.loads(shape)
        v = np.array(shape["vertices"])
        r = float(shape.get("rounding_radius", 0.0))
        area = 0.5 * np.sum(v[:, 0] * np.roll(v[:, 1], -1) - np.roll(v[:, 0], -1) * v[:, 1])
        perim = np.sum(np.hypot(*(np.roll(v, -1, axis=0) - v).T))
        length = v[:, 0].max() - v[:, 0].min() + 2 * r
        if shape["type"] != "Polygon" or area <= 0:
            fail.append(f"{name}: shape {shape['type']} area {area}: not a counter-clockwise polygon")
        print(f"{name}: {len(v)} vertices, length {length:.4f} cm, "
              f"area {area + perim * r + math.pi * r * r:.6f} cm^2")
        if not 0.2 < length < 0.6:
            fail.append(f"{name}: outline length {length} cm")

if fail:
    print("GSD check failed:", *fail, sep="\n  ")
    sys.exit(1)
print(f"gsd.hoomd read {frames_expected} frames; the last matches the run in every field")
