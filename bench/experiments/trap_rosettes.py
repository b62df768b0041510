#!/usr/bin/python3
"""Rosettes or layers: how the trapped rods' tips meet, from checkpoints.

The paper's trapped aggregate is layers of rods side by side, pointing into the
apex, with a tilt wall down the bisector: neighbouring tips are a rod's width
apart. The 2.4.1 record's rosettes are pie-shaped fans of rods whose pointed
ends meet, tip between flanks. A fan is a half-aster and fans tile the plug, so
a smoothed polarity field has no point defect there (its winding averages out
over a fan's width); what sets a fan apart is three or more tips in one spot.
Over the rods whose centre is in the trap triangle (resumed through the abrods
module, which must be on PYTHONPATH), with a rod's tip the foremost point of
its outline (sim.rod_outlines: vertex plus rounding):

  n_in             rods with their centre in the triangle
  polar_apex       <cos(a_i - a_apex)>: polar order along the direction into
                   the apex (1 for layers without tilt, cos(tilt / 2) with the
                   tilt wall, 0 for rods pointing every way)
  tip_gap_median   the median over those rods of the distance (cm) from a tip
                   to the nearest other tip
  in_rosettes      the share of those rods whose tip has two or more other
                   tips within --meet (0.06 cm unless given: between the
                   taper's 0.035 cm tip and the 0.11 cm width of every
                   outline's blunt end, so rods side by side never meet)
  rosettes         groups of three or more tips linked by gaps below --meet
  rods_per_rosette the mean size of those groups (0 if none)

  PYTHONPATH=build bench/experiments/trap_rosettes.py DIR/*.end.ckpt [--out F.csv]
  bench/experiments/trap_rosettes.py --table F.csv   (mean +- SE over seeds per point, markdown)
"""
import math
import sys

import numpy as np
import os

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.checkpoints import checkpoint_args, checkpoint_rows  # noqa: E402
from abrods.analysis.tables import write_rows  # noqa: E402
from abrods.analysis.trap import in_triangle, trap_triangle  # noqa: E402


MEET = 0.06  # cm: tips closer than this meet (the taper's tip is 0.035 cm, every blunt end 0.11 cm)
TABLE_COLUMNS = ["n_in", "polar_apex", "tip_gap_median", "in_rosettes", "rosettes", "rods_per_rosette"]


def groups(meets):
    """The groups of tips linked by meetings (single linkage), as lists of indices; meets[i, j]
    says whether tips i and j meet."""
    n = len(meets)
    parent = list(range(n))

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i, j in zip(*np.nonzero(np.triu(meets, 1))):
        parent[root(i)] = root(j)
    out = {}
    for i in range(n):
        out.setdefault(root(i), []).append(i)
    return list(out.values())


def measure(tri, apex_heading, pos, ang, reach, meet=MEET):
    """The row of one configuration: pos (n, 2), ang (n) and reach (n, the
    distance from centre to tip) of every rod; tri the trap's counter-clockwise
    triangle; apex_heading the angle of the direction into the apex."""
    trapped = np.array([in_triangle(x, tri) for x in pos], bool)
    n_in = int(np.count_nonzero(trapped))
    if n_in == 0:
        return {"n_in": 0, "polar_apex": 0.0, "tip_gap_median": 0.0, "in_rosettes": 0.0, "rosettes": 0,
                "rods_per_rosette": 0.0}
    a = ang[trapped]
    tips = pos[trapped] + np.column_stack([np.cos(a), np.sin(a)]) * reach[trapped][:, None]
    gap = np.hypot(*(tips[:, None, :] - tips[None, :, :]).transpose(2, 0, 1))
    np.fill_diagonal(gap, np.inf)
    near = np.sort(gap, axis=1)
    fans = [g for g in groups(gap < meet) if len(g) >= 3]
    return {
        "n_in": n_in,
        "polar_apex": float(np.mean(np.cos(a - apex_heading))),
        "tip_gap_median": float(np.median(near[:, 0])) if n_in > 1 else 0.0,
        "in_rosettes": float(np.mean(near[:, 1] < meet)) if n_in > 2 else 0.0,
        "rosettes": len(fans),
        "rods_per_rosette": float(np.mean([len(g) for g in fans])) if fans else 0.0,
    }


def of_sim(sim, meet=MEET):
    t = sim.trap
    if t is None:
        raise ValueError("the scene has no trap")
    tip = [max(float(np.max(np.vstack(pieces)[:, 0])), 0.0) + rounding for pieces, rounding in sim.rod_outlines]
    reach = np.array([tip[s] for s in sim.species])
    ax = t["axis"]
    return measure(trap_triangle(t), math.atan2(-ax[1], -ax[0]), np.asarray(sim.positions), np.asarray(sim.angles),
                   reach, meet)


def main():
    args = checkpoint_args(__doc__, "trap_rosettes", TABLE_COLUMNS, 3, lambda ap: ap.add_argument(
        "--meet", type=float, default=MEET, help=f"tips closer than this meet [{MEET} cm]"))
    if args is None:
        return
    if not 0.01 <= args.meet <= 0.2:
        sys.exit(f"trap_rosettes: --meet {args.meet}: give 0.01 <= meet <= 0.2 cm (a rod is 0.11 cm wide)")
    rows = checkpoint_rows(args.checkpoint, lambda sim: of_sim(sim, args.meet), "trap_rosettes")
    write_rows(args.out, rows)


if __name__ == "__main__":
    main()
