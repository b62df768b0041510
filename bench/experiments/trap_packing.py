#!/usr/bin/python3
"""How the rods fill the trap, from checkpoints: why eta = N0 a / A_t can pass 1.

eta counts a rod by its centre, so a rod at the brim counts whole while part
of it lies outside the triangle, and the model's rods are not hard: in a
plug they overlap. For each checkpoint (resumed through the abrods module,
which must be on PYTHONPATH), over the rods whose centre is in the trap
triangle (at rest or not, so eta's N0 is at most this count):

  n_in              rods with their centre in the triangle
  count_fraction    n_in a / A_t (eta if every one of them were at rest)
  inside_fraction   the part of their outlines inside the triangle, / A_t
  all_inside_fraction  the same over every rod, whatever its centre, / A_t
  overlap_fraction  the area the counted rods share pairwise, / (n_in a)
  covered_fraction  the triangle's share covered by any rod: the union of
                    all outlines, rasterised on a grid of --pixel cm
                    (0.002 unless given: a rod's tip is ~17 pixels wide)

count_fraction - inside_fraction is the brim's part; overlap_fraction the
compression. Outlines come from the checkpoint's scene (sim.rod_outlines);
a rounded outline is refused.

  PYTHONPATH=build bench/experiments/trap_packing.py DIR/*.end.ckpt [--out F.csv]
  bench/experiments/trap_packing.py --table F.csv   (mean +- SE over seeds per point, markdown)
"""
import sys

import numpy as np
import os

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.checkpoints import checkpoint_args, checkpoint_rows  # noqa: E402
from abrods.analysis.tables import write_rows  # noqa: E402
from abrods.analysis.trap import area, clip, covered_share, in_triangle, intersection, inward_normal, placed, reach, trap_triangle  # noqa: E402


PIXEL = 0.002  # cm: the raster of covered_fraction; a rod's tip (0.035 cm) is ~17 pixels


def packing(sim, pixel=PIXEL):
    t = sim.trap
    if t is None:
        raise ValueError("the scene has no trap")
    outlines = sim.rod_outlines
    if any(rounding > 0 for _, rounding in outlines):
        raise ValueError("a rounded outline: its overlaps are not polygon clips")
    tri = trap_triangle(t)
    edges = [(tri[i], inward_normal(tri[i], tri[(i + 1) % 3])) for i in range(3)]
    pos, ang, species = np.asarray(sim.positions), np.asarray(sim.angles), np.asarray(sim.species)
    areas = sim.rod_areas
    counted, centres, counted_area, inside_counted, inside_all, rods = [], [], 0.0, 0.0, 0.0, []
    for i in range(len(pos)):
        rod = placed(outlines[species[i]][0], pos[i], ang[i])
        rods.append(rod)
        inner = 0.0
        for piece in rod:
            for a, n in edges:
                piece = clip(piece, a, n)
            inner += area(piece)
        inside_all += inner
        if in_triangle(pos[i], tri):
            counted.append(rod)
            centres.append(pos[i])
            counted_area += areas[species[i]]
            inside_counted += inner
    # Outlines are about the centroid (the rod's position): two rods farther apart
    # than the sum of their radii share nothing.
    centres = np.array(centres).reshape(-1, 2)
    apart = 2 * reach(outlines)  # rounding is 0 here (refused above)
    shared = 0.0
    for i in range(len(counted)):
        near = np.flatnonzero(np.hypot(*(centres[i + 1:] - centres[i]).T) < apart) + i + 1
        for j in near:
            shared += sum(intersection(p, q) for p in counted[i] for q in counted[j])
    a_t = t["area"]
    return {
        "n_in": len(counted),
        "count_fraction": counted_area / a_t,
        "inside_fraction": inside_counted / a_t,
        "all_inside_fraction": inside_all / a_t,
        "overlap_fraction": shared / counted_area if counted_area else 0.0,
        "covered_fraction": covered_share(tri, rods, pixel),
    }


TABLE_COLUMNS = ["count_fraction", "inside_fraction", "overlap_fraction", "covered_fraction"]


def main():
    args = checkpoint_args(__doc__, "trap_packing", TABLE_COLUMNS, 3, lambda ap: ap.add_argument(
        "--pixel", type=float, default=PIXEL, help=f"raster spacing of covered_fraction [{PIXEL} cm]"))
    if args is None:
        return
    if not 0 < args.pixel <= 0.01:
        sys.exit(f"trap_packing: --pixel {args.pixel}: give 0 < pixel <= 0.01 cm (a rod's tip is 0.035 cm)")
    rows = checkpoint_rows(args.checkpoint, lambda sim: packing(sim, args.pixel), "trap_packing")
    write_rows(args.out, rows)


if __name__ == "__main__":
    main()
