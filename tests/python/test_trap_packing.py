"""bench/experiments/trap_packing.py on poses set by hand, where the trapped
area, the brim's share and the overlap are known in closed form."""
import math
import os
import sys

import numpy as np
import pytest

import abrods

sys.path.insert(0, os.path.join(os.environ.get("ABRODS_SOURCE", "."), "bench", "experiments"))
import trap_packing  # noqa: E402

L, W, T = 0.45, 0.11, 0.035  # the tapered rod: length, blunt and tip widths (cm)
XC = L * (W + 2 * T) / (3 * (W + T))  # its centroid's distance from the blunt end


def width_at(x):
    """Width of the tapered rod at x along its axis from the blunt end."""
    return W + (T - W) * x / L


@pytest.fixture
def sim():
    """A 60 degree trap and 20 rods, still."""
    return abrods.Simulation(abrods.Scene(trap_theta=60, count=20, tau="inf", v=0, tip_width=T))


def pose(sim, poses):
    """The first rods at `poses` (cm along the trap's axis from the apex, angle
    from the axis), the rest in a row along the box's far edge, outside the trap."""
    t = sim.trap
    n = sim.rod_count
    pos = np.column_stack([np.linspace(0.3, 8.3, n), np.full(n, 8.4)])
    ang = np.zeros(n)
    heading = math.atan2(t["axis"][1], t["axis"][0])
    for k, (along, turn) in enumerate(poses):
        pos[k] = np.array(t["apex"]) + along * np.array(t["axis"])
        ang[k] = heading + turn
    sim.positions, sim.angles = pos, ang
    return trap_packing.packing(sim), t


def brim(t):
    return t["arm"] * math.cos(t["half_angle"])


def test_two_rods_on_one_pose_share_their_whole_area(sim):
    r, t = pose(sim, [(2.5, 0.0), (2.5, 0.0)])
    a = sim.rod_areas[0]
    assert r["n_in"] == 2
    assert r["count_fraction"] == pytest.approx(2 * a / t["area"], rel=1e-9)
    assert r["inside_fraction"] == pytest.approx(r["count_fraction"], rel=1e-5)
    assert r["overlap_fraction"] == pytest.approx(0.5, rel=1e-5)
    # the union, rasterised at 0.002 cm: a rod's edge cuts pixels, so a few per mille
    assert r["covered_fraction"] == pytest.approx(a / t["area"], rel=5e-3)


def test_tips_that_meet_share_their_overlap(sim):
    # Two rods nose to nose, their tips overlapping by d: their centroids are
    # nearly two nose lengths apart, the farthest pair that can touch.
    d = 0.02
    r, _ = pose(sim, [(2.0, 0.0), (2.0 + 2 * (L - XC) - d, math.pi)])
    shared = d * T + (W - T) / L * d * d / 4  # the two tips' common part
    assert r["n_in"] == 2
    assert r["overlap_fraction"] == pytest.approx(shared / (2 * sim.rod_areas[0]), rel=1e-3)


def test_a_rod_centred_on_the_brim_counts_whole_and_lies_half_out(sim):
    # pointing out of the trap: the blunt part, up to the centroid, is inside
    r, t = pose(sim, [(brim(sim.trap) - 1e-6, 0.0)])
    rear = XC * (W + width_at(XC)) / 2
    assert r["n_in"] == 1
    assert r["count_fraction"] == pytest.approx(sim.rod_areas[0] / t["area"], rel=1e-9)
    assert r["inside_fraction"] == pytest.approx(rear / t["area"], rel=1e-4)
    assert r["all_inside_fraction"] == pytest.approx(r["inside_fraction"], rel=1e-9)
    assert r["overlap_fraction"] == 0
    # the brim runs along the raster's columns: the cut is off by up to a pixel across the rod
    assert r["covered_fraction"] == pytest.approx(rear / t["area"], abs=0.002 * W / t["area"])


def test_a_rod_outside_with_its_tip_inside_adds_to_the_covered_area_only(sim):
    # centre outside, pointing in: 0.1 cm less than the nose inside
    r, t = pose(sim, [(brim(sim.trap) + 0.1, math.pi)])
    nose = L - XC - 0.1
    tip_part = nose * (width_at(L - nose) + T) / 2
    assert r["n_in"] == 0 and r["count_fraction"] == 0
    assert r["all_inside_fraction"] == pytest.approx(tip_part / t["area"], rel=1e-3)


def test_refuses_a_scene_without_trap_and_a_rounded_outline():
    with pytest.raises(ValueError, match="no trap"):
        trap_packing.packing(abrods.Simulation(abrods.Scene(trap_enabled=False, count=5)))
    with pytest.raises(ValueError, match="rounded"):
        trap_packing.packing(abrods.Simulation(abrods.Scene(count=20, shape="rounded")))
