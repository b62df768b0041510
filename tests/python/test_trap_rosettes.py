"""bench/experiments/trap_rosettes.py on rods placed by hand, whose tips are known to meet
or not: layers side by side (none meet), fans of rods tip to tip (each a rosette), a pair
(not a rosette), and the checkpoint path through the module (the tip from the outline)."""
import math
import os
import sys

import numpy as np

import abrods

sys.path.insert(0, os.path.join(os.environ.get("ABRODS_SOURCE", "."), "bench", "experiments"))
import trap_rosettes  # noqa: E402

ARM, HALF = 20.0, math.radians(50)
TRI = [np.zeros(2), ARM * np.array([math.cos(HALF), -math.sin(HALF)]), ARM * np.array([math.cos(HALF), math.sin(HALF)])]
INTO_APEX = math.pi  # the trap opens along +x: rods heading -x point into the apex
REACH = 0.264  # the taper's centroid-to-tip distance (cm)


def measure(pos, ang):
    pos, ang = np.asarray(pos, float), np.asarray(ang, float)
    return trap_rosettes.measure(TRI, INTO_APEX, pos, ang, np.full(len(ang), REACH))


def fan(tip, rods, spread_deg, heading):
    """rods whose tips meet at `tip`, their headings spread over spread_deg about heading."""
    turns = heading + np.radians(np.linspace(-spread_deg / 2, spread_deg / 2, rods))
    pos = [np.asarray(tip) - REACH * np.array([math.cos(a), math.sin(a)]) for a in turns]
    return pos, list(turns)


def test_layers_side_by_side_have_no_rosette():
    """Rows of rods 0.11 cm apart (a blunt end's width), all pointing into the apex."""
    pos = [(x, y) for x in np.arange(3.0, 7.0, 0.5) for y in np.arange(-1.0, 1.0, 0.11)]
    row = measure(pos, np.full(len(pos), INTO_APEX))
    assert row["n_in"] == len(pos)
    assert row["polar_apex"] > 0.999
    assert abs(row["tip_gap_median"] - 0.11) < 1e-9
    assert (row["in_rosettes"], row["rosettes"], row["rods_per_rosette"]) == (0.0, 0, 0.0)


def test_fans_tip_to_tip_are_rosettes():
    pos, ang = [], []
    for k, centre in enumerate([(4.0, 0.0), (5.5, 1.0), (6.5, -1.0)]):
        p, a = fan(centre, 4 + k, 120, INTO_APEX + k)
        pos += p
        ang += a
    row = measure(pos, ang)
    assert row["n_in"] == 15
    assert row["tip_gap_median"] == 0.0  # every tip meets another exactly
    assert row["in_rosettes"] == 1.0
    assert row["rosettes"] == 3
    assert abs(row["rods_per_rosette"] - 5.0) < 1e-12
    assert abs(row["polar_apex"]) < 0.9


def test_two_tips_are_not_a_rosette():
    pos, ang = fan((5.0, 0.0), 2, 60, INTO_APEX)
    row = measure(pos, ang)
    assert (row["in_rosettes"], row["rosettes"]) == (0.0, 0)


def test_rods_outside_the_trap_are_not_counted():
    pos, ang = fan((-3.0, 0.0), 5, 120, 0.0)
    row = measure(pos, ang)
    assert row["n_in"] == 0 and row["rosettes"] == 0


def test_a_fan_in_a_simulated_trap_through_the_module():
    """of_sim takes the tip from the outline: the taper's foremost vertex, REACH from its centroid."""
    sim = abrods.Simulation(abrods.Scene(trap_theta=60, count=20, tau="inf", v=0))
    t = sim.trap
    n = sim.rod_count
    pos = np.column_stack([np.linspace(0.3, 8.3, n), np.full(n, 8.4)])
    ang = np.zeros(n)
    heading = math.atan2(-t["axis"][1], -t["axis"][0])
    p, a = fan(np.array(t["apex"]) + 2.0 * np.array(t["axis"]), 5, 100, heading)
    pos[:5], ang[:5] = p, a
    sim.positions, sim.angles = pos, ang
    row = trap_rosettes.of_sim(sim)
    assert row["n_in"] == 5
    assert row["rosettes"] == 1 and row["rods_per_rosette"] == 5.0
    assert row["tip_gap_median"] < 1e-3  # the engine holds poses in single precision
