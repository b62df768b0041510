"""Renders a frame with abrods and reads it back with matplotlib's PNG reader:
the image has the asked-for width, and the pixel at every rod's centre (from
the XYZ of the same final state) has that rod's colour: its species' colour,
or with --output.png-color orientation the hue of its angle.

usage: check_png.py ABRODS WORKDIR species|orientation [abrods flags...]
"""
import colorsys
import math
import os
import subprocess
import sys

import matplotlib.image
import numpy as np

abrods, workdir, color, flags = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
os.makedirs(workdir, exist_ok=True)
png, xyz, width = os.path.join(workdir, "f%d.png"), os.path.join(workdir, "s.xyz"), 600
subprocess.run([abrods, "--quiet", "--output.png", png, "--output.png-size", str(width),
                "--output.png-color", color, "--output.snapshot", xyz] + flags, check=True,
               stdout=subprocess.DEVNULL)
img = matplotlib.image.imread(png % 0)[:, :, :3]

with open(xyz) as f:
    n = int(f.readline())
    head = f.readline()
    rows = [f.readline().split() for _ in range(n)]
lx = float(head.split('Lattice="')[1].split()[0]) * 10  # mm, as abrods draws
# Colours go by the scene's species order (--species), not by which rod the
# file happens to list first.
species = flags[flags.index("--species") + 1].split(",") if "--species" in flags else []
for r in rows:
    if r[0] not in species:
        species.append(r[0])

palette = [(0.90, 0.62, 0.00), (0.34, 0.71, 0.91)]  # png_render.cpp's first two
margin = 0.02 * width
scale = (width - 2 * margin) / lx
failures, checked = [], 0
if img.shape[1] != width:
    failures.append(f"image is {img.shape[1]} px wide, asked {width}")
for r in rows:
    x, y = float(r[1]) * 10, float(r[2]) * 10
    px, py = margin + x * scale, margin + (lx - y) * scale
    got = img[int(py), int(px)]
    if color == "species":
        want = palette[species.index(r[0])]
    else:
        a = math.atan2(float(r[9]), float(r[8]))  # the dipole
        want = colorsys.hsv_to_rgb((a / (2 * math.pi)) % 1.0, 0.75, 0.92)
    checked += 1
    if np.max(np.abs(got - np.array(want))) > 0.03:
        failures.append(f"rod at ({r[1]}, {r[2]}) cm: pixel {got.round(2)}, expected {np.round(want, 2)}")
print(f"checked {checked} rod centres in a {img.shape[1]}x{img.shape[0]} frame ({color})")
for f_ in failures[:10]:
    print("FAIL:", f_)
sys.exit(1 if failures else 0)
