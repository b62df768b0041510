"""The trap's geometry in a simulation's frame: its triangle, clipping rods' outlines to it,
distances to it, and the area fraction at a threshold."""
from __future__ import annotations

import math
from typing import Any, Mapping, Sequence

import numpy as np


def clip(poly, a, n):
    """The part of the convex polygon poly (list of points) with n.(p - a) >= 0."""
    out = []
    for i in range(len(poly)):
        p, q = poly[i], poly[(i + 1) % len(poly)]
        dp, dq = float(np.dot(n, p - a)), float(np.dot(n, q - a))
        if dp >= 0:
            out.append(p)
        if (dp >= 0) != (dq >= 0):
            out.append(p + (q - p) * (dp / (dp - dq)))
    return out


def area(poly: Sequence[np.ndarray]) -> float:
    if len(poly) < 3:
        return 0.0
    x = np.array([p[0] for p in poly])
    y = np.array([p[1] for p in poly])
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def inward_normal(a, b):
    """Of the edge a -> b of a counter-clockwise polygon."""
    return np.array([-(b - a)[1], (b - a)[0]])


def intersection(p, q):
    """Area shared by two convex counter-clockwise polygons."""
    c = p
    for i in range(len(q)):
        c = clip(c, q[i], inward_normal(q[i], q[(i + 1) % len(q)]))
        if len(c) < 3:
            return 0.0
    return area(c)


def placed(pieces, pos, angle):
    c, s = math.cos(angle), math.sin(angle)
    r = np.array([[c, -s], [s, c]])
    return [list(np.asarray(p) @ r.T + pos) for p in pieces]


def reach(outlines):
    """The farthest any rod of the species' outlines (sim.rod_outlines) reaches from its
    centre: two rods whose centres are farther apart than twice this share nothing."""
    return max(float(np.max(np.hypot(*np.vstack(pieces).T))) + rounding for pieces, rounding in outlines)


def trap_triangle(t: Mapping[str, Any]) -> np.ndarray:
    ax = np.array(t["axis"])
    h = t["half_angle"]
    apex = np.array(t["apex"])

    def turned(a):
        return np.array([math.cos(a) * ax[0] - math.sin(a) * ax[1], math.sin(a) * ax[0] + math.cos(a) * ax[1]])

    return [apex, apex + t["arm"] * turned(-h), apex + t["arm"] * turned(h)]  # counter-clockwise


def in_triangle(p: np.ndarray, tri: np.ndarray) -> bool:
    """p inside the counter-clockwise triangle tri (trap_triangle's)."""
    return all(np.dot(inward_normal(tri[i], tri[(i + 1) % 3]), p - tri[i]) >= 0 for i in range(3))


def covered_share(tri, rods, pixel):
    """The share of the triangle tri inside any of rods (lists of convex
    counter-clockwise pieces): pixel centres tested against every piece."""
    lo, hi = np.min(tri, axis=0), np.max(tri, axis=0)
    nx, ny = (np.ceil((hi - lo) / pixel)).astype(int)
    xs, ys = lo[0] + (np.arange(nx) + 0.5) * pixel, lo[1] + (np.arange(ny) + 0.5) * pixel

    def inside(poly, gx, gy):
        ok = np.ones((len(gy), len(gx)), bool)
        for i in range(len(poly)):
            a, b = poly[i], poly[(i + 1) % len(poly)]
            n = inward_normal(a, b)
            ok &= (n[0] * (gx[None, :] - a[0]) + n[1] * (gy[:, None] - a[1])) >= 0
        return ok

    covered = np.zeros((ny, nx), bool)
    for rod in rods:
        for piece in rod:
            p = np.asarray(piece)
            i0, j0 = np.maximum(np.floor((p.min(axis=0) - lo) / pixel).astype(int), 0)
            i1, j1 = np.minimum(np.ceil((p.max(axis=0) - lo) / pixel).astype(int), (nx, ny))
            if i0 < i1 and j0 < j1:
                covered[j0:j1, i0:i1] |= inside(piece, xs[i0:i1], ys[j0:j1])
    in_tri = inside(tri, xs, ys)
    return np.count_nonzero(covered & in_tri) / np.count_nonzero(in_tri)


def frame(t):
    """The trap's apex and its axis' angle from +x."""
    ax = np.array(t["axis"])
    return np.array(t["apex"]), math.atan2(ax[1], ax[0])


def distance_to_triangle(p: np.ndarray, tri: np.ndarray) -> float:
    """The distance from p to the triangle (0 inside it)."""
    if in_triangle(p, tri):
        return 0.0
    d = []
    for i in range(3):
        a, b = tri[i], tri[(i + 1) % 3]
        u = np.clip(np.dot(p - a, b - a) / np.dot(b - a, b - a), 0.0, 1.0)
        d.append(float(np.hypot(*(p - (a + u * (b - a))))))
    return min(d)


def phi_at(theta_deg: float, fill: float, side: float, arm: float) -> float:
    """The box's rod area fraction at a threshold: fill times the trap's area (arm^2 sin(theta) / 2)
    over the box's (side^2), as the rod count is set by fill = N a / A_t."""
    return fill * arm * arm * math.sin(math.radians(theta_deg)) / 2.0 / (side * side)
