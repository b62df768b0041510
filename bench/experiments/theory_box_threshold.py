#!/usr/bin/python3
"""The theory's threshold in another box, from a threshold seen in one:
theta_c = (phi v^2 tau / D_eff)^(1/(1+alpha)) at fixed v, tau and D_eff
gives theta_2 = theta_1 (phi_2 / phi_1)^(1/(1+alpha)), where phi is the bulk
area fraction at the threshold. At a threshold the trap is (nearly) empty, so
phi = fill x A_t(theta) / side^2 with A_t = L^2 sin(theta) / 2 (as
thetac_fit_rows.py takes it): phi_2 depends on theta_2 itself, and theta_2 is
the root of theta - theta_1 (phi_2(theta) / phi_1)^(1/(1+alpha)) in (0, 180)
degrees (one root: the difference is convex there, as minus a positive power
below 1 of sin(theta) is, zero at 0 and negative just above it).

A bound carries over: theta_2 grows with theta_1, so a threshold at or below
theta_1 in one box puts the other's at or below theta_2, and at or above
likewise.

  bench/experiments/theory_box_threshold.py --theta 140 --from-side 12.285 --to-side 17.55
"""
import argparse
import math
import sys
import os

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.trap import phi_at  # noqa: E402


def carried(theta1, side1, side2, alpha, fill, arm):
    phi1 = phi_at(theta1, fill, side1, arm)

    def gap(t):
        return t - theta1 * (phi_at(t, fill, side2, arm) / phi1) ** (1.0 / (1.0 + alpha))

    lo, hi = 1e-9, 180.0
    while hi - lo > 1e-9:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if gap(mid) > 0 else (mid, hi)
    return 0.5 * (lo + hi)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--theta", type=float, required=True, help="the threshold seen (deg), (0, 180)")
    ap.add_argument("--from-side", type=float, required=True, help="side of the box it was seen in (cm)")
    ap.add_argument("--to-side", type=float, required=True, help="side of the other box (cm)")
    ap.add_argument("--alpha", type=float, action="append", help="wall-energy exponent [2 and 3]")
    ap.add_argument("--fill", type=float, default=1.2, help="rod area / trap area, phi_r/F [1.2]")
    ap.add_argument("--arm", type=float, default=4.5, help="trap arm L (cm) [4.5]")
    a = ap.parse_args()
    if not 0 < a.theta < 180:
        sys.exit(f"theory_box_threshold: --theta {a.theta:g}: give an angle in (0, 180) degrees")
    for flag, x in (("--from-side", a.from_side), ("--to-side", a.to_side), ("--fill", a.fill),
                    ("--arm", a.arm)):
        if not (x > 0 and math.isfinite(x)):
            sys.exit(f"theory_box_threshold: {flag} {x:g}: must be positive and finite")
    alphas = a.alpha or [2.0, 3.0]
    for x in alphas:
        if not (x >= 0 and math.isfinite(x)):
            sys.exit(f"theory_box_threshold: --alpha {x:g}: must be in [0, inf)")
    print(f"| alpha | phi in the {a.from_side:g} cm box at {a.theta:g}° | theta_c in the "
          f"{a.to_side:g} cm box | phi there |")
    print("| --- | --- | --- | --- |")
    for x in alphas:
        t = carried(a.theta, a.from_side, a.to_side, x, a.fill, a.arm)
        print(f"| {x:g} | {phi_at(a.theta, a.fill, a.from_side, a.arm):.4f} | {t:.1f}° | "
              f"{phi_at(t, a.fill, a.to_side, a.arm):.4f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
