"""The Python module against the command line and against numpy: the same
keys and seed give the same time series; bad keywords raise ValueError with
the command line's message; the arrays have the right shapes, units and
values (eta recomputed from them); Ctrl-C stops a run between steps."""
import math
import os
import signal
import subprocess
import threading

import numpy as np
import pytest

import abrods

BINARY = os.environ.get("ABRODS_BIN", "abrods")


def cli(*args):
    return subprocess.run([BINARY, *args], capture_output=True, text=True)


def test_same_keys_and_seed_give_the_cli_time_series(tmp_path):
    keys = ["--trap.theta", "100", "--seed", "3", "--duration", "12", "--tau", "20",
            "--species", "A,B", "--B.run-time", "2", "--A.count", "150", "--B.count", "100"]
    c = cli("-q", *keys, "--output.timeseries", str(tmp_path / "cli.csv"))
    assert c.returncode == 0, c.stderr
    scene = abrods.Scene(trap_theta=100, seed=3, duration=12, tau=20, species=["A", "B"],
                         B_run_time=2, A_count=150, B_count=100,
                         output_timeseries=str(tmp_path / "py.csv"))
    with abrods.Simulation(scene) as sim:
        sim.run(12)
    assert (tmp_path / "cli.csv").read_text() == (tmp_path / "py.csv").read_text()
    table = np.genfromtxt(tmp_path / "cli.csv", delimiter=",", names=True)
    assert np.allclose(sim.eta, table["eta1"], rtol=1e-5, atol=1e-9)
    assert np.allclose(sim.timeseries["n_rest_B"], table["n_rest_Brods"])
    assert sim.eta[-1] > 0  # the trap fills: the comparison is not of zeros


@pytest.mark.parametrize("keys,flags", [
    ({"trap_theta": 200}, ["--trap.theta", "200"]),
    ({"tau": -1}, ["--tau", "-1"]),
    ({"box_type": "hexagon"}, ["--box.type", "hexagon"]),
    ({"contact_rod_trap_friction": 20}, ["--contact.rod-trap-friction", "20"]),
    ({"species": "A,B", "B_v": 500}, ["--species", "A,B", "--B.v", "500"]),
])
def test_bad_keywords_raise_the_cli_message(keys, flags):
    with pytest.raises(ValueError) as e:
        abrods.Scene(**keys)
    c = cli("--duration", "0", *flags)
    assert c.returncode == 2
    assert c.stderr.strip() == "abrods: " + str(e.value)


def test_unknown_keyword_is_refused():
    with pytest.raises(ValueError, match="unknown key 'trap_angle'"):
        abrods.Scene(trap_angle=90)


def test_arrays_shapes_units_and_eta_from_numpy():
    scene = abrods.Scene(trap_theta=60, seed=2, tau=20, output_sample_every=1)
    sim = abrods.Simulation(scene)
    sim.run(40)
    n = sim.rod_count
    side = 8.685
    assert sim.positions.shape == (n, 2) and sim.velocities.shape == (n, 2)
    assert sim.angles.shape == (n,) and sim.species.shape == (n,)
    assert np.all((sim.positions >= 0) & (sim.positions < side))  # cm, in the box
    assert sim.time == pytest.approx(40) and sim.step_count == 2000
    # eta = N0 a / A_t: rods inside the trap triangle that moved less than
    # rest_speed x interval over the last sampling interval.
    before = sim.unwrapped_positions
    sim.run(1)
    after = sim.unwrapped_positions
    speed = np.hypot(*(after - before).T) / 1.0
    t = sim.trap
    inside = t.contains(sim.positions)  # the simulator's own test (tests/python/test_trap.py)
    n0 = np.count_nonzero(inside & (speed < t.rest_speed))
    assert n0 > 10
    eta = n0 * sim.rod_areas[0] / t.area
    assert sim.eta[-1] == pytest.approx(eta, rel=1e-12)
    assert t.area == pytest.approx(0.5 * 4.5 ** 2 * math.sin(math.radians(60)))
    # Rods outside the trap that run free move at v = 0.34 cm/s (cm/s, not
    # mm/s); many outside are slowed in clusters, so the fastest quarter.
    free = ~inside
    assert np.quantile(np.hypot(*sim.velocities[free].T), 0.75) == pytest.approx(0.34, rel=0.1)


def area_and_centroid(p):
    """Shoelace area and centroid of a counter-clockwise polygon."""
    x, y = p[:, 0], p[:, 1]
    cross = x * np.roll(y, -1) - np.roll(x, -1) * y
    a = 0.5 * np.sum(cross)
    return a, np.array([np.sum((x + np.roll(x, -1)) * cross), np.sum((y + np.roll(y, -1)) * cross)]) / (6 * a)


@pytest.mark.parametrize("shape", ["tapered", "stepped"])
def test_outlines_match_the_areas_and_the_shape_keys(shape):
    sim = abrods.Simulation(abrods.Scene(trap_enabled=False, count=5, shape=shape, tip_width=0.035))
    (pieces, rounding), = sim.rod_outlines
    assert rounding == 0
    parts = [area_and_centroid(p) for p in pieces]
    assert all(a > 0 for a, _ in parts)  # counter-clockwise
    total = sum(a for a, _ in parts)
    assert total == pytest.approx(sim.rod_areas[0], rel=1e-12)
    assert np.hypot(*sum(a * c for a, c in parts)) / total == pytest.approx(0, abs=1e-12)
    pts = np.vstack(pieces)
    assert np.ptp(pts[:, 0]) == pytest.approx(0.45, rel=1e-12)
    assert np.ptp(pts[:, 1]) == pytest.approx(0.11, rel=1e-12)
    front = pts[np.isclose(pts[:, 0], pts[:, 0].max())]  # the pointed end is toward +x
    assert np.ptp(front[:, 1]) == pytest.approx(0.035, rel=1e-12)


def test_angles_are_a_view_and_poses_can_be_set():
    sim = abrods.Simulation(abrods.Scene(trap_enabled=False, count=50, tau="inf", v=0))
    a = sim.angles
    with pytest.raises(ValueError):
        a[0] = 1.0  # read-only
    sim.angles = np.zeros(50)
    p = np.column_stack([np.linspace(0.5, 8, 50), np.full(50, 4.0)])
    sim.positions = p
    assert np.allclose(sim.positions, p, atol=1e-6)
    assert np.allclose(a, 0.0)  # the view follows the state
    with pytest.raises(ValueError, match="shape"):
        sim.positions = np.zeros((3, 2))


def test_overlap_splits_out_the_seams():
    # Pairs meet across seams only in a periodic box, and they are some of all
    # touching points, no deeper than the deepest.
    def dense(box):
        sim = abrods.Simulation(abrods.Scene(trap_enabled=False, box_side=4, area_fraction=0.4,
                                             tau=1, placement="lattice", dt=0.01, box_type=box))
        sim.run(2)
        return sim.overlap
    p, w = dense("periodic"), dense("square")
    assert 0 < p["seam_touching"] < p["touching"]
    assert 0 < p["seam_max_mm"] <= p["max_mm"]
    assert w["touching"] > 0 and w["seam_touching"] == 0 and w["seam_max_mm"] == 0


def test_checkpoint_resumes_exactly(tmp_path):
    scene = abrods.Scene(trap_theta=90, seed=4, duration=6)
    whole = abrods.Simulation(scene)
    whole.run(3)
    whole.checkpoint(str(tmp_path / "c.ckpt"))
    whole.run(3)
    resumed = abrods.resume(str(tmp_path / "c.ckpt"))
    assert resumed.time == pytest.approx(3)
    resumed.run(3)
    assert np.array_equal(whole.positions, resumed.positions)
    assert np.array_equal(whole.eta, resumed.eta)


def test_ctrl_c_stops_between_steps():
    sim = abrods.Simulation(abrods.Scene(duration=1000))
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sim.run(1000)
    assert 0 < sim.time < 1000
    assert sim.step_count == round(sim.time / sim.dt)
    sim.run(0.1)  # still usable


def test_the_docs_example_runs(tmp_path):
    script = os.path.join(os.environ.get("ABRODS_SOURCE", "."), "docs", "examples", "theta_sweep.py")
    out = tmp_path / "eta.png"
    p = subprocess.run(["/usr/bin/python3", script, "--angles", "60,140", "--duration", "10",
                        "--seeds", "1", "--out", str(out)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert out.stat().st_size > 1000 and p.stdout.count("theta") == 2
