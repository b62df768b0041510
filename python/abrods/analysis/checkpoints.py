"""Tools that measure checkpoints (abrods.resume): their rows, their command line, and their
table of means per point."""
from __future__ import annotations

import argparse
import csv
import math
import os
import statistics
import sys
from collections import defaultdict


def checkpoint_point(checkpoint):
    """The checkpoint's workdir and point, its seed and suffix left out."""
    workdir, name = checkpoint.split("/", 1)
    name = name.split(".end.ckpt")[0].split(".ckpt")[0]
    return workdir, ", ".join(kv for kv in name.split(",") if not kv.startswith("seed="))


def table(path, columns, digits=3):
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
