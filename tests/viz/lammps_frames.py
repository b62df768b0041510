"""Reading what `abrods --export-lammps` writes and what its deck dumps: the
data file, the deck's comment lines (the trap's triangle, each species' centre
on its bead chain), and the frames of traj.lammpstrj, with every rod's length
and centre, unwrapped with the image flags.
"""
import shutil
import sys

import numpy as np


def lammps_or_skip():
    """The path of Debian's `lmp`; exits 77 (skipped) when it is not installed."""
    lmp = shutil.which("lmp")
    if lmp is None:
        print("SKIPPED: LAMMPS is not installed (Debian package lammps; "
              "`bash scripts/deps --test` installs it)")
        sys.exit(77)
    return lmp


def read_data(path):
    """Atoms of data.abrods sorted by id (columns id type x y z molecule q mux
    muy muz) and the box ({"x": (lo, hi), "y": (lo, hi)})."""
    with open(path) as f:
        lines = f.read().splitlines()
    box = {}
    for line in lines:
        parts = line.split()
        if len(parts) == 4 and parts[2] in ("xlo", "ylo"):
            box[parts[2][0]] = (float(parts[0]), float(parts[1]))
    start = next(i for i, l in enumerate(lines) if l.startswith("Atoms")) + 2
    a = np.array([[float(x) for x in l.split()] for l in lines[start:] if l.strip()])
    return a[np.argsort(a[:, 0])], box


def read_deck(path):
    """The deck's text, its time step, its trap (apex, tip, tip as a 3 x 2
    array, or None) and each species' centre on its chain, in mm from the
    first bead toward the last, in the order of the data file's rods."""
    with open(path) as f:
        deck = f.read()
    lines = deck.splitlines()
    dt = float(next(l.split()[1] for l in lines if l.startswith("timestep")))
    trap = None
    for l in lines:
        if l.startswith("# trap: apex"):
            v = [float(x) for x in l.split()[3:] if x != "tip"]
            trap = np.array(v).reshape(3, 2)
    centres = [float(l.split()[4]) for l in lines
               if l.startswith("# species ") and l.split()[3] == "centre:"]
    return deck, dt, trap, centres


def frames(path):
    """(step, {column: array}) for each frame of a LAMMPS custom dump."""
    with open(path) as f:
        while True:
            if not f.readline():
                return
            step = int(f.readline())
            f.readline()
            n = int(f.readline())
            for _ in range(4):
                f.readline()
            cols = f.readline().split()[2:]
            a = np.array([[float(x) for x in f.readline().split()] for _ in range(n)])
            yield step, {c: a[:, k] for k, c in enumerate(cols)}


class Rods:
    """Each rod's beads (by index into the sorted atoms) and where its centre
    sits on the chain, from the data file and the deck."""

    def __init__(self, data, box, species_centres):
        self.lo = np.array([box["x"][0], box["y"][0]])
        self.lx = box["x"][1] - box["x"][0]
        self.ly = box["y"][1] - box["y"][0]
        mol = data[:, 5].astype(int)
        self.beads = [np.where(mol == m)[0] for m in sorted(set(mol[mol > 0]))]
        # The species of a rod is the order of its first bead's type among
        # the species' first types (types are numbered species by species).
        first_types = sorted({int(data[b[0], 1]) for b in self.beads})
        self.centre = np.array([species_centres[first_types.index(int(data[b[0], 1]))]
                                for b in self.beads])
        self.first = np.array([b[0] for b in self.beads])
        self.last = np.array([b[-1] for b in self.beads])

    def unwrapped(self, d):
        return d["x"] + d["ix"] * self.lx, d["y"] + d["iy"] * self.ly

    def lengths(self, x, y):
        """First-to-last bead distance of every rod."""
        return np.hypot(x[self.last] - x[self.first], y[self.last] - y[self.first])

    def centres(self, x, y):
        """Every rod's centre (abrods' rod position), unwrapped."""
        seg = np.stack([x[self.last] - x[self.first], y[self.last] - y[self.first]], axis=1)
        e = seg / np.linalg.norm(seg, axis=1)[:, None]
        return np.stack([x[self.first], y[self.first]], axis=1) + self.centre[:, None] * e

    def folded(self, p):
        """Points folded into the periodic box."""
        return self.lo + np.mod(p - self.lo, [self.lx, self.ly])


def inside_triangle(p, tri):
    """Which points p (N x 2) lie inside the triangle tri (3 x 2)."""
    def side(a, b):
        return (b[0] - a[0]) * (p[:, 1] - a[1]) - (b[1] - a[1]) * (p[:, 0] - a[0])
    s = [side(tri[k], tri[(k + 1) % 3]) for k in range(3)]
    return ((s[0] >= 0) & (s[1] >= 0) & (s[2] >= 0)) | ((s[0] <= 0) & (s[1] <= 0) & (s[2] <= 0))



def bead_diameters(deck):
    """Each bead type's diameter, from the deck's pair_coeff i i lines."""
    return {int(p[1]): float(p[4]) for p in (l.split() for l in deck.splitlines())
            if p and p[0] == "pair_coeff" and p[1] == p[2]}


def overlaps(d, diameters, lo, size, periodic):
    """Depths (mm) by which beads of different bodies overlap in frame d
    (sigma_ij - r, sigma_ij the mean of the two diameters), for rod-rod and
    for rod-wall pairs."""
    from scipy.spatial import cKDTree
    p = np.stack([d["x"], d["y"]], axis=1) - lo
    if periodic:
        p = np.mod(p, size)
    reach = max(diameters.values())
    tree = cKDTree(p, boxsize=size if periodic else None)
    pairs = tree.query_pairs(reach, output_type="ndarray")
    mol = d["mol"].astype(int)
    pairs = pairs[mol[pairs[:, 0]] != mol[pairs[:, 1]]]
    dd = p[pairs[:, 0]] - p[pairs[:, 1]]
    if periodic:
        dd -= size * np.round(dd / size)
    types = d["type"].astype(int)
    sigma = 0.5 * (np.vectorize(diameters.get)(types[pairs[:, 0]]) +
                   np.vectorize(diameters.get)(types[pairs[:, 1]]))
    depth = sigma - np.hypot(dd[:, 0], dd[:, 1])
    wall = (mol[pairs[:, 0]] == 0) | (mol[pairs[:, 1]] == 0)
    return depth[~wall & (depth > 0)], depth[wall & (depth > 0)]
