#!/usr/bin/python3
"""How deep rods overlap at the seams of a periodic box, against a walled
one: the bulk benchmark scene (1000 rods in a 9.6 cm box, area fraction
0.34, tau = inf), per seed the deepest touching point and the deepest one of
a pair that meets across a seam, over samples 1 s apart (docs/model.md,
"Periodic boundaries").

  PYTHONPATH=build /usr/bin/python3 bench/experiments/seam_overlaps.py --box periodic --seeds 1 2 3 4
"""
import argparse
import os
import sys

import abrods

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--box", default="periodic", choices=["periodic", "square"])
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4])
    ap.add_argument("--samples", type=int, default=20)
    a = ap.parse_args()
    print("seed,deepest_mm,deepest_at_seam_mm")
    for seed in a.seeds:
        sim = abrods.Simulation(abrods.Scene(os.path.join(ROOT, "bench", "scenes", "bulk.ini"),
                                             count=1000, box_side=9.6, tau="inf", seed=seed,
                                             box_type=a.box))
        deepest = seam = 0.0
        for _ in range(a.samples):
            sim.run(1)
            o = sim.overlap
            deepest, seam = max(deepest, o["max_mm"]), max(seam, o["seam_max_mm"])
        print(f"{seed},{deepest:.3f},{seam:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
