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
import argparse
import csv
import math
import os
import statistics
import sys
from collections import defaultdict

import numpy as np

from csv_out import write_rows

PIXEL = 0.002  # cm: the raster of covered_fraction; a rod's tip (0.035 cm) is ~17 pixels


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


def area(poly):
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


def trap_triangle(t):
    ax = np.array(t["axis"])
    h = t["half_angle"]
    apex = np.array(t["apex"])

    def turned(a):
        return np.array([math.cos(a) * ax[0] - math.sin(a) * ax[1], math.sin(a) * ax[0] + math.cos(a) * ax[1]])

    return [apex, apex + t["arm"] * turned(-h), apex + t["arm"] * turned(h)]  # counter-clockwise


def in_triangle(p, tri):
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


def checkpoint_point(checkpoint):
    """The checkpoint's workdir and point, its seed and suffix left out."""
    workdir, name = checkpoint.split("/", 1)
    name = name.split(".end.ckpt")[0].split(".ckpt")[0]
    return workdir, ", ".join(kv for kv in name.split(",") if not kv.startswith("seed="))


def table(path, columns=TABLE_COLUMNS, digits=3):
    """Prints the CSV's columns as mean +- SE over the runs of each point (markdown)."""
    groups = defaultdict(list)
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            groups[checkpoint_point(r["checkpoint"])].append(r)
    print("| workdir | point | runs | " + " | ".join(columns) + " |")
    print("| --- | --- | --- |" + " --- |" * len(columns))
    for (workdir, point), rows in sorted(groups.items(), key=lambda g: (g[0][0], float(g[1][0]["trap_theta_deg"]), g[0][1])):
        cells = []
        for c in columns:
            x = [float(r[c]) for r in rows]
            se = statistics.stdev(x) / math.sqrt(len(x)) if len(x) > 1 else float("nan")
            cells.append(f"{statistics.fmean(x):.{digits}f} ± {se:.{digits}f}")
        print(f"| {workdir} | {point} | {len(rows)} | " + " | ".join(cells) + " |")


def checkpoint_rows(paths, measure_sim, tool):
    """One row per checkpoint: its workdir/name, time and trap angle, then measure_sim(sim)'s
    columns (floats rounded to 6 digits); exits naming the file when one cannot be read."""
    try:
        import abrods
    except ImportError:
        sys.exit(f"{tool}: the abrods module is not on PYTHONPATH (build it; PYTHONPATH=build)")
    rows = []
    for path in paths:
        if not os.path.isfile(path):
            sys.exit(f"{tool}: {path}: no such checkpoint")
        try:
            sim = abrods.resume(path)
            row = measure_sim(sim)
        except (ValueError, RuntimeError) as e:
            sys.exit(f"{tool}: {path}: {e}")
        rows.append({"checkpoint": os.path.join(os.path.basename(os.path.dirname(path)), os.path.basename(path)),
                     "time_s": round(sim.time, 6), "trap_theta_deg": round(math.degrees(2 * sim.trap["half_angle"]), 6),
                     **{k: (round(v, 6) if isinstance(v, float) else v) for k, v in row.items()}})
    return rows


def checkpoint_args(doc, tool, columns, digits, add_options):
    """The command line shared by the checkpoint tools: checkpoints and --out, or --table CSV
    (which is printed here, and None returned); add_options(parser) adds the tool's own."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("checkpoint", nargs="*")
    ap.add_argument("--out", help="CSV to write [stdout]")
    ap.add_argument("--table", metavar="CSV", help="print the CSV's means per point instead")
    add_options(ap)
    args = ap.parse_args()
    if args.table:
        if args.checkpoint:
            sys.exit(f"{tool}: --table reads a CSV; give no checkpoints with it")
        if not os.path.isfile(args.table):
            sys.exit(f"{tool}: --table {args.table}: no such file")
        table(args.table, columns, digits)
        return None
    if not args.checkpoint:
        sys.exit(f"{tool}: give checkpoints, or --table CSV")
    return args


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
