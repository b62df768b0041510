"""Runs xyz_reference (a scene, its outputs, and the final state read straight
from the Sim) and returns that state: what a third-party reader of the
outputs must find."""
import os
import subprocess
import sys
from dataclasses import dataclass


@dataclass
class Reference:
    box_type: str
    lx: float
    ly: float
    time: float
    names: list
    rows: list  # per rod: x y angle vx vy (cm, rad, cm/s) then the two image counters


def run(output_flag, file_name):
    """argv: EXE WORKDIR FRAMES [abrods flags...]; returns (output path, frames, Reference)."""
    exe, workdir, frames, flags = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]
    os.makedirs(workdir, exist_ok=True)
    out = os.path.join(workdir, file_name)
    ref_path = os.path.join(workdir, "reference.txt")
    subprocess.run([exe, ref_path, "--quiet", output_flag, out] + flags, check=True)
    with open(ref_path) as f:
        head = f.readline().split()
        rows = [line.split() for line in f]
    ref = Reference(head[1], float(head[2]), float(head[3]), float(head[5]), [r[0] for r in rows],
                    [r[1:] for r in rows])
    assert len(ref.rows) == int(head[7])
    return out, frames, ref
