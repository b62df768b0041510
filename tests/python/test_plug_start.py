"""bench/experiments/plug_start.py: a filled trap carried into another box.
The plug keeps its poses relative to the trap, the bulk keeps clear of it,
the rod count is the target's, and abrods starts from the file with the plug
in the trap."""
import csv
import math
import os
import subprocess
import sys

import numpy as np
import pytest

import abrods

SOURCE = os.environ.get("ABRODS_SOURCE", ".")
sys.path.insert(0, os.path.join(SOURCE, "bench", "experiments"))
import plug_start  # noqa: E402
import trap_packing  # noqa: E402

BINARY = os.environ.get("ABRODS_BIN", os.path.join(SOURCE, "build", "src", "abrods"))
KEYS = {"trap_theta": 80, "count": 60, "tau": "inf", "v": 0}


@pytest.fixture
def source(tmp_path):
    """A checkpoint whose first 12 rods sit in its trap, in two rows along the axis."""
    sim = abrods.Simulation(abrods.Scene(box_side=8.685, **KEYS))
    t = sim.trap
    pos, ang = np.array(sim.positions), np.array(sim.angles)
    axis = np.array(t["axis"])
    side = np.array([-axis[1], axis[0]])
    heading = math.atan2(axis[1], axis[0])
    for k in range(12):
        pos[k] = np.array(t["apex"]) + (1.2 + 0.4 * (k // 2)) * axis + (0.15 if k % 2 else -0.15) * side
        ang[k] = heading + math.pi + 0.01 * k  # pointed end toward the apex
    sim.positions, sim.angles = pos, ang
    path = str(tmp_path / "source.ckpt")
    sim.checkpoint(path)
    return abrods.resume(path), path


def relative(t, p):
    axis = np.array(t["axis"])
    d = np.asarray(p) - np.array(t["apex"])
    return np.array([np.dot(d, axis), axis[0] * d[1] - axis[1] * d[0]])


def test_the_plug_keeps_its_poses_and_the_bulk_keeps_clear(source):
    src, _ = source
    target = abrods.Simulation(abrods.Scene(box_side=12.285, seed=5, **KEYS))
    rows, plug = plug_start.plug_placement(src, target, margin=0.9)
    assert plug == 12
    assert len(rows) == target.rod_count
    ts, tt = src.trap, target.trap
    turn = math.atan2(tt["axis"][1], tt["axis"][0]) - math.atan2(ts["axis"][1], ts["axis"][0])
    for k in range(12):
        p = (float(rows[k]["x"]), float(rows[k]["y"]))
        assert relative(tt, p) == pytest.approx(relative(ts, src.positions[k]), abs=1e-7)
        d = math.remainder(float(rows[k]["angle"]) - src.angles[k] - turn, 2 * math.pi)
        assert d == pytest.approx(0.0, abs=1e-7)
    tri = trap_packing.trap_triangle(tt)
    for r in rows[12:]:
        assert plug_start.distance_to_triangle(np.array([float(r["x"]), float(r["y"])]), tri) >= 0.9


def test_a_radius_carries_only_the_rods_near_the_apex(source):
    src, _ = source
    target = abrods.Simulation(abrods.Scene(box_side=12.285, seed=5, **KEYS))
    # The fixture's rows lie 1.2, 1.6, 2.0, ... cm along the axis, 0.15 cm off it.
    rows, plug = plug_start.plug_placement(src, target, margin=0.9, radius=2.05)
    assert plug == 6
    assert len(rows) == target.rod_count
    for r in rows[:plug]:
        assert relative(target.trap, (float(r["x"]), float(r["y"])))[0] <= 2.0 + 1e-7
    full, _ = plug_start.plug_placement(src, target, margin=0.9)
    assert rows[:plug] == full[:plug]


class Posed:
    """What plug_placement reads of a simulation, posed by hand: a trap with any
    apex and axis (abrods' traps all open along +x), two species."""

    def __init__(self, apex, heading, positions, angles, species):
        self.trap = {"apex": apex, "axis": (math.cos(heading), math.sin(heading)),
                     "half_angle": math.radians(40), "arm": 4.5, "area": 10.0}
        self.positions, self.angles = np.array(positions, float), np.array(angles, float)
        self.species = np.array(species)
        self.species_names = ["A", "B"]
        self.rod_count = len(species)


def test_a_plug_turned_and_moved_with_its_trap_keeps_its_poses_and_species():
    # Source trap at (1, 2) opening along 30 deg; target at (5, 5) along 120 deg.
    s_head, t_head = math.radians(30), math.radians(120)
    along = [(1.0, 0.2), (2.0, -0.3), (3.0, 0.0)]
    src_pos = [(1 + a * math.cos(s_head) - b * math.sin(s_head), 2 + a * math.sin(s_head) + b * math.cos(s_head))
               for a, b in along] + [(9.0, 9.0)]
    src = Posed((1.0, 2.0), s_head, src_pos, [0.1, 0.2, 0.3, 0.4], [0, 1, 0, 1])
    # The target's own placement: two A and two B far from its trap, one B near it.
    tgt = Posed((5.0, 5.0), t_head, [(20, 20), (21, 20), (5.1, 5.5), (22, 20), (23, 20)],
                [0, 0, 0, 0, 0], [0, 0, 1, 1, 1])
    rows, plug = plug_start.plug_placement(src, tgt, margin=0.5)
    assert plug == 3
    turn = t_head - s_head
    for (a, b), r in zip(along, rows):
        want = (5 + a * math.cos(t_head) - b * math.sin(t_head), 5 + a * math.sin(t_head) + b * math.cos(t_head))
        assert (float(r["x"]), float(r["y"])) == pytest.approx(want, abs=1e-7)
    assert [float(r["angle"]) for r in rows[:3]] == pytest.approx([0.1 + turn, 0.2 + turn, 0.3 + turn], abs=1e-7)
    # The plug took two A and one B; the bulk makes up the target's 2 A and 3 B from
    # its own rods clear of the trap: the B at (5.1, 5.5) is inside it and left out.
    assert [r["species"] for r in rows] == ["A", "B", "A", "B", "B"]
    assert [(float(r["x"]), float(r["y"])) for r in rows[3:]] == [(22, 20), (23, 20)]


def test_another_trap_or_too_large_a_margin_is_refused(source):
    src, _ = source
    other = abrods.Simulation(abrods.Scene(box_side=12.285, **dict(KEYS, trap_theta=100)))
    with pytest.raises(ValueError, match="differs from the target's in half_angle"):
        plug_start.plug_placement(src, other, margin=0.9)
    target = abrods.Simulation(abrods.Scene(box_side=12.285, **KEYS))
    with pytest.raises(ValueError, match="give a smaller --margin"):
        plug_start.plug_placement(src, target, margin=6.0)


@pytest.mark.parametrize("radius", ["0", "-1", "nan"])
def test_a_radius_that_is_not_positive_is_refused(source, tmp_path, radius):
    _, ckpt = source
    p = subprocess.run([sys.executable, os.path.join(SOURCE, "bench", "experiments", "plug_start.py"),
                        ckpt, "trap_theta=80", "--out", str(tmp_path / "p.csv"), "--radius", radius],
                       capture_output=True, text=True)
    assert p.returncode != 0
    assert f"--radius {float(radius)}: give a radius > 0 cm" in p.stderr
    assert not (tmp_path / "p.csv").exists()


def test_abrods_starts_with_the_plug_in_its_trap(source, tmp_path):
    _, ckpt = source
    out, series = tmp_path / "plug.csv", tmp_path / "ts.csv"
    keys = [f"{k}={v}" for k, v in dict(KEYS, box_side=12.285).items()]
    p = subprocess.run([sys.executable, os.path.join(SOURCE, "bench", "experiments", "plug_start.py"),
                        ckpt, *keys, "--out", str(out)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert "12 of 60 rods in the trap" in p.stdout
    p = subprocess.run([BINARY, "--quiet", "--box.side", "12.285", "--trap.theta", "80", "--tau", "inf",
                        "--v", "0", "--placement", "file", "--placement-file", str(out), "--duration", "1",
                        "--output.sample-every", "0.5", "--output.timeseries", str(series)],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    with open(series) as f:
        first = next(csv.DictReader(f))
    assert int(first["n_trap_A[rods]"]) == 12
