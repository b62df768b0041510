"""`abrods --export-lammps DIR` refuses a scene its deck cannot carry: exit 2,
one line naming every style it cannot carry, and nothing written (DIR is not
created, no output file appears). A scene it carries is exported, an XYZ
snapshot interval becoming the deck's dump interval. Needs no LAMMPS.

usage: check_lammps_refusals.py ABRODS WORKDIR
"""
import os
import shutil
import subprocess
import sys

abrods, workdir = os.path.abspath(sys.argv[1]), sys.argv[2]
shutil.rmtree(workdir, ignore_errors=True)
os.makedirs(workdir)
failures = []


def expect(ok, what):
    if not ok:
        failures.append(what)


def export(flags):
    deck = os.path.join(workdir, "deck")
    shutil.rmtree(deck, ignore_errors=True)
    r = subprocess.run([abrods, "--export-lammps", "deck"] + flags.split(), cwd=workdir,
                       capture_output=True, text=True)
    return r, deck


REFUSED = [
    ("--contact.rods-collide false", ["contact.rods-collide false"]),
    ("--output.png f%05d.png --output.png-every 1", ["output png-frames"]),
    ("--output.gsd t.gsd", ["output gsd-trajectory"]),
    ("--output.checkpoint c.bin --output.checkpoint-every 10", ["output checkpoint"]),
    ("--output.timeseries eta.csv", ["output timeseries"]),
    ("--output.summary summary.csv", ["output timeseries"]),
    ("--diffusion 1e-6", ["translational-diffusion"]),
    ("--epsilon 0.5", ["kick-noise"]),
    ("--contact.rods-collide false --diffusion 1e-6 --output.png f%05d.png",
     ["contact.rods-collide false", "translational-diffusion", "output png-frames"]),
]
for flags, names in REFUSED:
    r, deck = export(flags)
    expect(r.returncode == 2, f"{flags}: exit {r.returncode}, not 2 ({r.stdout}{r.stderr})")
    msg = r.stdout + r.stderr
    expect(msg.count("\n") == 1, f"{flags}: not one line: {msg!r}")
    for n in names:
        expect(n in msg, f"{flags}: the message does not name {n}: {msg!r}")
    expect("--export-lammps" in msg, f"{flags}: the message does not name --export-lammps")
    expect(not os.path.exists(deck), f"{flags}: the refused export created {deck}")
    left = sorted(set(os.listdir(workdir)))
    expect(left == [], f"{flags}: files left behind: {left}")

# Carried: an XYZ snapshot interval is the deck's dump interval; the export
# runs nothing, so the snapshot file is not written.
r, deck = export("--output.snapshot s.xyz --output.snapshot-every 2 --dynamics inertial")
expect(r.returncode == 0, f"a scene with snapshots is refused: {r.stdout}{r.stderr}")
if r.returncode == 0:
    with open(os.path.join(deck, "in.abrods")) as f:
        lines = f.read().splitlines()
    dt = float(next(l.split()[1] for l in lines if l.startswith("timestep")))
    every = int(next(l.split()[3] for l in lines if l.startswith("variable every")))
    expect(every == round(2 / dt), f"dump every {every} steps, snapshot-every 2 s is {2 / dt:g}")
    expect(any("bodyforces early" in l for l in lines), "the rigid bodies sum forces late")
    expect("neigh_modify delay 0 every 1 check yes" in lines, "the deck keeps LAMMPS' delay")
    expect(not os.path.exists(os.path.join(workdir, "s.xyz")), "the export wrote s.xyz")
for f_ in failures:
    print("FAIL:", f_)
print(f"{len(REFUSED)} refused scenes, 1 carried: {len(failures)} failures")
sys.exit(1 if failures else 0)
