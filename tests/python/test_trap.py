"""abrods.Trap, the simulator's trap geometry asked from numpy: contains() is the
test the trap's columns make (n_trap counts the rods it holds), the distance
outside and the tips agree with points whose answer is known, bad arrays are
refused by name, and a scene without a trap has none."""
import math

import numpy as np
import pytest

import abrods


@pytest.fixture(scope="module")
def filled():
    sim = abrods.Simulation(abrods.Scene(trap_theta=60, seed=2, tau=20, output_sample_every=1))
    sim.run(20)
    return sim


def test_contains_counts_what_n_trap_counts(filled):
    inside = filled.trap.contains(filled.positions)
    assert inside.shape == (filled.rod_count,) and inside.dtype == bool
    assert np.count_nonzero(inside) == filled.n_trap_A[-1]
    assert filled.n_trap_A[-1] > 10  # the trap holds rods: the comparison is not of zeros
    # distance_outside is 0 exactly where contains is true, and positive elsewhere.
    away = filled.trap.distance_outside(filled.positions)
    assert np.array_equal(away == 0, inside) and np.all(away >= 0)


def test_the_geometry_agrees_with_known_points(filled):
    t = filled.trap
    apex, axis, h = np.array(t.apex), np.array(t.axis), t.half_angle
    assert h == pytest.approx(math.radians(30)) and t.arm == pytest.approx(4.5)
    assert t.area == pytest.approx(0.5 * t.arm ** 2 * math.sin(2 * h), rel=1e-12)
    tips = t.tips
    assert tips.shape == (2, 2)
    for tip, sign in zip(tips, (1, -1)):
        d = tip - apex
        assert np.hypot(*d) == pytest.approx(t.arm, rel=1e-12)
        assert math.atan2(axis[0] * d[1] - axis[1] * d[0], axis @ d) == pytest.approx(sign * h)
    mouth = tips.mean(axis=0)
    normal = np.array([-axis[1], axis[0]])
    pts = np.array([apex + 0.5 * (mouth - apex),  # on the bisector, inside
                    apex - 0.1 * axis,  # behind the apex: the apex is nearest
                    mouth + 0.2 * axis,  # beyond the mouth, facing the segment between the tips
                    tips[0] + 0.3 * normal,  # beside tip 0 (at +h, on the normal's side)
                    # off the middle of arm 0, along its outward normal
                    apex + 0.5 * (tips[0] - apex) + 0.25 * (-math.sin(h) * axis + math.cos(h) * normal)])
    assert t.contains(pts).tolist() == [True, False, False, False, False]
    assert t.distance_outside(pts) == pytest.approx([0, 0.1, 0.2, 0.3, 0.25], abs=1e-12)
    # One point in, one answer out; a list is an array.
    assert t.contains(list(pts[0])) is True
    assert t.distance_outside(tuple(pts[1])) == pytest.approx(0.1)


def test_bad_points_are_refused_by_name(filled):
    t = filled.trap
    with pytest.raises(ValueError, match=r"Trap.contains: give an N x 2 array .* not shape \(3,\)"):
        t.contains([1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match=r"not shape \(4, 3\)"):
        t.distance_outside(np.zeros((4, 3)))
    with pytest.raises(ValueError, match="Trap.distance_outside: point 1 is not finite"):
        t.distance_outside([[1.0, 1.0], [math.nan, 1.0]])
    assert t.contains(np.zeros((0, 2))).shape == (0,)


def test_members_read_as_keys_too(filled):
    t = filled.trap
    assert t["apex"] == t.apex and t["half_angle"] == t.half_angle
    assert set(dict(t)) == {"apex", "axis", "half_angle", "arm", "area", "rest_speed", "tips"}
    with pytest.raises(KeyError, match="no member 'theta'"):
        t["theta"]
    assert "theta=60 deg" in repr(t)


def test_no_trap_is_none():
    sim = abrods.Simulation(abrods.Scene(trap_enabled=False, count=5))
    assert sim.trap is None
