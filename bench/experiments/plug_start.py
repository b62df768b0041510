#!/usr/bin/python3
"""A trap that starts full: a placement file (abrods --placement file) whose
trap holds the plug of a filled run, for runs that approach the transition
from the filled side (does a full trap stay full, or empty?) beside the
usual runs from an empty trap.

The rods whose centre lies in the trap triangle of --source (a checkpoint of
a run that filled its trap, resumed through the abrods module, which must be
on PYTHONPATH) keep their place and orientation relative to the trap and are
moved rigidly onto the trap of the target scene. The target is given as
abrods.Scene keywords (KEY=VALUE: box_side=12.285 trap_theta=100 seed=3 ...)
and must have the source's trap (angle and arm) and species. Its other rods
are those of the target's own random placement (no overlaps, none in the
trap) whose centre is at least --margin from the triangle (unless given,
twice a rod's farthest reach from its centre, so that none touches the
plug), in placement order: the file holds as many
rods as the target scene has, so the run's rod count is the target's.

--radius R carries only the plug rods whose centre lies within R cm of the
apex: a smaller plug of the same packing and order, cut from the full one,
for runs that ask how a plug's growth depends on its size (the theory's
dr/dt = (phi v^2 tau / theta - D_eff theta^alpha) / r makes d(r^2)/dt, so
dN/dt, the same for every size r; plug_growth.py). The rest of the trap is
left empty and the rods not carried join the bulk.

  PYTHONPATH=build bench/experiments/plug_start.py SOURCE.end.ckpt --out P.csv \\
      box_side=12.285 trap_theta=100 seed=3 [--margin CM] [--radius CM]

It prints the plug's size: rods carried over, and their count fraction
n a / A_t (eta if all were at rest).
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.cli import keyword  # noqa: E402
from abrods.analysis.tables import write_rows  # noqa: E402
from abrods.analysis.trap import distance_to_triangle, frame, in_triangle, reach, trap_triangle  # noqa: E402


def plug_placement(source, target, margin, radius=math.inf):
    """The rows species,x,y,angle of the target's rods with the source's plug
    (its rods within radius of the apex) in its trap, and the number of plug
    rods."""
    ts, tt = source.trap, target.trap
    if ts is None or tt is None:
        raise ValueError("the source and the target must both have a trap")
    for k in ("half_angle", "arm"):
        if not math.isclose(ts[k], tt[k], rel_tol=1e-9):
            raise ValueError(f"the source's trap differs from the target's in {k} "
                             f"({ts[k]:.6g} against {tt[k]:.6g})")
    names = target.species_names
    if source.species_names != names:
        raise ValueError(f"the source's species {source.species_names} are not the target's {names}")
    (a0, r0), (a1, r1) = frame(ts), frame(tt)
    turn = r1 - r0
    rot = np.array([[math.cos(turn), -math.sin(turn)], [math.sin(turn), math.cos(turn)]])
    tri_s, tri_t = trap_triangle(ts), trap_triangle(tt)
    rows = []
    sp, pos, ang = np.asarray(source.species), np.asarray(source.positions), np.asarray(source.angles)
    for i in range(len(pos)):
        if in_triangle(pos[i], tri_s) and math.hypot(*(pos[i] - a0)) <= radius:
            p = rot @ (pos[i] - a0) + a1
            rows.append({"species": names[sp[i]], "x": f"{p[0]:.9g}", "y": f"{p[1]:.9g}",
                         "angle": f"{math.remainder(ang[i] + turn, 2 * math.pi):.9g}"})
    plug = len(rows)
    need = target.rod_count - plug
    if need < 0:
        raise ValueError(f"the plug has {plug} rods, more than the target's {target.rod_count}")
    # The bulk: the target's own rods far enough from the trap, in placement order. Its
    # species mix is the target's rods' less the plug's, count by count.
    left = {n: int(np.sum(np.asarray(target.species) == k)) for k, n in enumerate(names)}
    for r in rows:
        left[r["species"]] -= 1
    if any(v < 0 for v in left.values()):
        raise ValueError("the plug holds more rods of a species than the target has")
    sp, pos, ang = np.asarray(target.species), np.asarray(target.positions), np.asarray(target.angles)
    for i in range(len(pos)):
        n = names[sp[i]]
        if left[n] > 0 and distance_to_triangle(pos[i], tri_t) >= margin:
            rows.append({"species": n, "x": f"{pos[i][0]:.9g}", "y": f"{pos[i][1]:.9g}",
                         "angle": f"{math.remainder(ang[i], 2 * math.pi):.9g}"})
            left[n] -= 1
    if any(v > 0 for v in left.values()):
        raise ValueError(f"too few of the target's rods lie {margin:g} cm or more from the trap "
                         f"to fill the bulk ({sum(left.values())} short): give a smaller --margin")
    return rows, plug


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("source", help="checkpoint of a run whose trap is full")
    ap.add_argument("keys", nargs="+", type=keyword, metavar="KEY=VALUE", help="the target scene")
    ap.add_argument("--out", required=True, help="placement CSV to write")
    ap.add_argument("--margin", type=float, help="least distance of a bulk rod's centre from the "
                    "trap [twice a rod's reach]")
    ap.add_argument("--radius", type=float, default=math.inf, help="carry only the plug rods whose "
                    "centre lies within this many cm of the apex [all]")
    args = ap.parse_args()
    if not os.path.isfile(args.source):
        sys.exit(f"plug_start: {args.source}: no such checkpoint")
    if args.margin is not None and not 0 <= args.margin <= 10:
        sys.exit(f"plug_start: --margin {args.margin}: give 0 <= margin <= 10 cm")
    if not 0 < args.radius <= math.inf:
        sys.exit(f"plug_start: --radius {args.radius}: give a radius > 0 cm")
    try:
        import abrods
    except ImportError:
        sys.exit("plug_start: the abrods module is not on PYTHONPATH (build it; PYTHONPATH=build)")
    try:
        source = abrods.resume(args.source)
        target = abrods.Simulation(abrods.Scene(**dict(args.keys)))
        margin = args.margin
        if margin is None:
            margin = 2 * reach(target.rod_outlines)
        rows, plug = plug_placement(source, target, margin, args.radius)
    except (ValueError, RuntimeError) as e:
        sys.exit(f"plug_start: {e}")
    write_rows(args.out, rows)
    area = sum(target.rod_areas[target.species_names.index(r["species"])] for r in rows[:plug])
    print(f"plug_start: {args.out}: {plug} of {len(rows)} rods in the trap, count fraction "
          f"{area / target.trap['area']:.3f}")


if __name__ == "__main__":
    main()
