"""Exports a trap scene with `abrods --export-lammps`, runs its deck with
Debian's LAMMPS (`lmp`) for the scene's whole duration, and compares the
trap's filling with abrods' own runs of the same scene.

Checks: LAMMPS runs every step; in every frame of its dump (one a second)
every rod keeps its length (first to last bead, unwrapped with the image
flags, within 1e-3 mm of the exported chain) and stays in the plane (|z| <
1e-11 mm: rounding keeps it below 1e-12 mm; bodies that turn out of the
plane grow it exponentially, past 1e-9 mm in 60 s of the small trap); no
two beads overlap deeper than 0.2 mm at the end (the bound abrods' contacts
keep); and the number of rods whose centre lies in the trap's triangle,
averaged over the second half of the run (abrods' averaging window),

- exceeds a uniform spread's count in the triangle by three Poisson
  standard deviations (the trap fills), and
- agrees with the mean of abrods' runs with seeds 1..SEEDS within
  3 s sqrt(1 + 1/SEEDS), s the seed-to-seed standard deviation of that
  average in abrods: the deck's one run is taken as one more draw from
  abrods' spread, and the test fails when it departs by more than three
  standard errors of the difference.

docs/visualization.md explains the choice.

usage: check_lammps_filling.py ABRODS WORKDIR SEEDS TIMEOUT_S [abrods flags...]
Exit 77 (skipped) when lmp is not installed: `scripts/deps --test` installs it.
"""
import csv
import os
import shutil
import subprocess
import sys

import numpy as np

import lammps_frames as lf

lmp = lf.lammps_or_skip()

abrods, workdir, seeds, timeout = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[4])
flags = sys.argv[5:]
shutil.rmtree(workdir, ignore_errors=True)
deckdir = os.path.join(workdir, "deck")
out = subprocess.run([abrods, "--export-lammps", deckdir] + flags, check=True,
                     capture_output=True, text=True).stdout
print(out.strip())

data, box = lf.read_data(os.path.join(deckdir, "data.abrods"))
deck, dt, trap, centres = lf.read_deck(os.path.join(deckdir, "in.abrods"))
if trap is None:
    sys.exit("the scene has no trap (give --trap.theta)")
steps = int(next(l.split()[3] for l in deck.splitlines() if l.startswith("variable steps")))
duration = steps * dt
every = max(1, round(1.0 / dt))  # a frame a second
run = subprocess.run([lmp, "-in", "in.abrods", "-var", "every", str(every), "-log", "log.lammps",
                      "-echo", "none", "-screen", "none"], cwd=deckdir, timeout=timeout)
failures = []


def expect(ok, what):
    if not ok:
        failures.append(what)


expect(run.returncode == 0, f"lmp exited {run.returncode}; see {deckdir}/log.lammps")
rods = lf.Rods(data, box, centres)
length0 = rods.lengths(data[:, 2], data[:, 3])
t_lmp, n_lmp, worst_len, worst_z, last_step = [], [], 0.0, 0.0, -1
for step, d in lf.frames(os.path.join(deckdir, "traj.lammpstrj")):
    x, y = rods.unwrapped(d)
    worst_len = max(worst_len, float(np.abs(rods.lengths(x, y) - length0).max()))
    worst_z = max(worst_z, float(np.abs(d["z"]).max()))
    c = rods.folded(rods.centres(x, y))
    t_lmp.append(step * dt)
    n_lmp.append(int(lf.inside_triangle(c, trap).sum()))
    last_step = step
t_lmp, n_lmp = np.array(t_lmp), np.array(n_lmp)
expect(last_step >= steps - every, f"the dump ends at step {last_step} of {steps}")
expect(worst_len < 1e-3, f"a rod's length changed by {worst_len:g} mm: not rigid")
expect(worst_z < 1e-11, f"a bead left the plane by {worst_z:g} mm")
# Bead overlaps at the end, against the bound abrods' contacts keep (none
# deeper than 0.2 mm; README, docs/model.md "Contacts").
_, final = next(lf.frames(os.path.join(deckdir, "final.dump")))
periodic = "boundary p p p" in deck
rr, rw = lf.overlaps(final, lf.bead_diameters(deck), rods.lo, np.array([rods.lx, rods.ly]),
                     periodic)
for name, o in (("rod-rod", rr), ("rod-trap/wall", rw)):
    print(f"{name} bead overlaps at the end: {len(o)} pairs" +
          (f", median {np.median(o):.3g} mm, 90% {np.percentile(o, 90):.3g} mm, max "
           f"{o.max():.3g} mm" if len(o) else ""))
deepest = max([0.0] + [float(o.max()) for o in (rr, rw) if len(o)])
expect(deepest < 0.2, f"beads overlap by {deepest:g} mm at the end, deeper than 0.2 mm")

# abrods' own runs of the scene, seeds 1..SEEDS.
other_flags = [f for k, f in enumerate(flags)  # the deck's --seed is not abrods' seeds
               if f != "--seed" and (k == 0 or flags[k - 1] != "--seed")]
t_ab, n_ab = None, []
for seed in range(1, seeds + 1):
    path = os.path.join(workdir, f"abrods_seed{seed}.csv")
    subprocess.run([abrods, "-q"] + other_flags + ["--seed", str(seed), "--output.timeseries",
                                                   path, "--output.report", "false"], check=True)
    with open(path) as f:
        rows = list(csv.reader(f))
    head, body = rows[0], np.array([[float(v) for v in r] for r in rows[1:]])
    cols = [k for k, h in enumerate(head) if h.startswith("n_trap_")]
    t_ab = body[:, 0]
    n_ab.append(body[:, cols].sum(axis=1))
n_ab = np.array(n_ab)

late_lmp = float(n_lmp[t_lmp >= duration / 2].mean())
late_ab = n_ab[:, t_ab >= duration / 2].mean(axis=1)
mean_ab, sd_ab = float(late_ab.mean()), float(late_ab.std(ddof=1))
tol = 3.0 * sd_ab * np.sqrt(1.0 + 1.0 / seeds)
print(f"rods in the trap's triangle, mean over t >= {duration / 2:.4g} s: LAMMPS {late_lmp:.1f}; "
      f"abrods {mean_ab:.1f} (seed-to-seed sd {sd_ab:.1f}, {seeds} seeds: "
      + ", ".join(f"{v:.1f}" for v in late_ab) + f"); difference {late_lmp - mean_ab:+.1f}, "
      f"tolerance {tol:.1f}")
print("time [s] | LAMMPS | abrods mean (min-max over seeds)")
for t in sorted({duration / 8, duration / 4, duration / 2, duration}):
    k = int(np.argmin(np.abs(t_lmp - t)))
    j = int(np.argmin(np.abs(t_ab - t)))
    print(f"{t_ab[j]:g} | {n_lmp[k]} | {n_ab[:, j].mean():.1f} "
          f"({n_ab[:, j].min():.0f}-{n_ab[:, j].max():.0f})")
print(f"LAMMPS ran {steps} steps of {dt:.4g} s ({duration:.4g} s); worst change of a rod's length "
      f"{worst_len:.2g} mm, largest |z| {worst_z:.2g} mm")
expect(sd_ab > 0, "abrods' runs do not differ from seed to seed: no spread to compare with")
# That the trap fills at all: more rods than a uniform spread would put in the
# triangle, by 3 Poisson standard deviations (the tolerance above alone is
# wide enough to pass an empty trap when abrods' seeds spread widely).
tri = trap[1:] - trap[0]
uniform = len(rods.beads) * 0.5 * abs(np.cross(tri[0], tri[1])) / (rods.lx * rods.ly)
print(f"a uniform spread puts {uniform:.1f} rods in the triangle")
expect(late_lmp > uniform + 3 * np.sqrt(uniform),
       f"the deck's trap holds {late_lmp:.1f} rods, not above a uniform spread's {uniform:.1f}")
expect(abs(late_lmp - mean_ab) <= tol,
       f"the deck's trap holds {late_lmp:.1f} rods, abrods' {mean_ab:.1f} +- {tol:.1f}")
for f_ in failures:
    print("FAIL:", f_)
sys.exit(1 if failures else 0)
