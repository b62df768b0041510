#!/usr/bin/python3
"""The rows `thetac-predict fit` reads, from the abrods-thetac tables of (l)
(bench/experiments/l_thetac_parts.sh): each simulated threshold with the
theory's parameters at that threshold, for one joint fit of D_eff and alpha.

The theory's phi is the bulk area fraction. At a threshold the trap is
(nearly) empty, so phi = N a / A_box with N a = fill x A_t(theta_c), the
trap's area A_t = L^2 sin(theta_c) / 2: it depends on theta_c itself, so
phi is computed at each measured threshold (its interval's ends are not
propagated into phi). Rows by the table's param:

  box.side, fill          param = phi, value = phi at the threshold
  v                       param = v, value = v, phi column = phi at the threshold
  epsilon                 param = tau, value = the free rod's persistence at epsilon
                          (kick-persistence = friction, docs/data/noise/kick_mapping.csv,
                          as thetac_eps_plot.py reads it), phi column = phi at the threshold
  other (e.g. friction)   left out, and said: the theory has no such parameter

--estimator picks the threshold: plateau (thetac_deg, the default: where
eta crosses halfway between the trapped and free plateaus) or half
(thetac_end_filled_deg: where half the seeds end filled, the all-or-nothing
reading, with its binomial interval; for runs that start full, whose free
side need not reach a plateau). A half threshold whose interval is open at
one end (no angle where every run, or none, ended filled) is left out and
said: the fit weighs rows by their intervals. Every row gets its persistence time in
a tau column: --tau (that of the runs' noise) where the table holds the noise
fixed, the mapping's where it sweeps epsilon. Rows without a threshold ("no threshold in range") are left out and
said (there is no phi at a threshold that was not seen). A threshold that two
tables share (the families' common point at the defaults, e.g. box 8.685 cm,
fill 1.2 and v 0.34 cm/s) gives the same phi, v and theta_c twice: it is kept
once, and said, so that it does not weigh double in the fit. A phi row's v,
for that comparison, is --v (the speed where not swept); the rows do not
record it, so `thetac-predict fit --v` must be the same speed.

  bench/experiments/thetac_fit_rows.py docs/data/sweeps/thetac_box_19l_table.csv \\
      docs/data/sweeps/thetac_fill_19l_table.csv docs/data/sweeps/thetac_v_19l_table.csv \\
      --tau 0.216 --out docs/data/sweeps/thetac_fit_rows.csv
  build/theory/thetac-predict fit --csv docs/data/sweeps/thetac_fit_rows.csv --fit-alpha
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.noise import KICK_MAPPING, persistence_of  # noqa: E402
from abrods.analysis.tables import write_rows  # noqa: E402
from abrods.analysis.trap import phi_at  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("table", nargs="+", help="abrods-thetac tables (param,value,thetac_deg,...)")
    ap.add_argument("--tau", type=float, required=True, help="persistence time of the runs' noise (s)")
    ap.add_argument("--box-side", type=float, default=8.685, help="box side where not swept (cm)")
    ap.add_argument("--fill", type=float, default=1.2, help="phi_r/F where not swept")
    ap.add_argument("--arm", type=float, default=4.5, help="trap arm L (cm)")
    ap.add_argument("--v", type=float, default=0.34, help="rod speed where not swept (cm/s)")
    ap.add_argument("--estimator", choices=("plateau", "half"), default="plateau",
                    help="the threshold: plateau (thetac_deg) or half (thetac_end_filled_deg) [plateau]")
    ap.add_argument("--out", help="CSV to write (default: stdout)")
    a = ap.parse_args()
    col = "thetac_deg" if a.estimator == "plateau" else "thetac_end_filled_deg"
    lo_col, hi_col = col.replace("_deg", "_lo_deg"), col.replace("_deg", "_hi_deg")
    if not (a.tau > 0 and a.box_side > 0 and a.fill > 0 and a.arm > 0 and a.v > 0):
        sys.exit("thetac_fit_rows: --tau, --box-side, --fill, --arm and --v must be positive")
    out = []
    seen = {}
    tau_of = persistence_of(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", KICK_MAPPING))
    for path in a.table:
        if not os.path.exists(path):
            sys.exit(f"thetac_fit_rows: {path}: no such file")
        name = os.path.basename(path)  # messages name the table, wherever it is
        with open(path) as f:
            for r in csv.DictReader(f):
                p, value = r["param"], r["value"]
                th = r.get(col, "")
                side, fill, tau = a.box_side, a.fill, a.tau
                if p == "box.side":
                    side = float(value)
                elif p == "fill":
                    fill = float(value)
                elif p == "epsilon":
                    tau = tau_of(float(value))
                    if math.isnan(tau):
                        sys.exit(f"thetac_fit_rows: {name}: epsilon={value} is outside the measured mapping "
                                 "(docs/data/noise/kick_mapping.csv)")
                elif p != "v":
                    print(f"thetac_fit_rows: {name}: param {p} left out (not a parameter of the "
                          "theory)", file=sys.stderr)
                    continue
                if not th:
                    print(f"thetac_fit_rows: {name}: {p}={value}: no threshold in range, left out",
                          file=sys.stderr)
                    continue
                if not (r.get(lo_col) and r.get(hi_col)):
                    print(f"thetac_fit_rows: {name}: {p}={value}: the threshold's interval is open "
                          "at one end, left out", file=sys.stderr)
                    continue
                phi = f"{phi_at(float(th), fill, side, a.arm):.6g}"
                key = (phi, f"{float(value) if p == 'v' else a.v:g}", f"{tau:.6g}", th)
                if key in seen:
                    print(f"thetac_fit_rows: {name}: {p}={value}: the threshold of {seen[key]} "
                          "(same phi, v, tau and theta_c), kept once", file=sys.stderr)
                    continue
                seen[key] = f"{os.path.basename(path)}:{p}={value}"
                param = {"v": "v", "epsilon": "tau"}.get(p, "phi")
                row = {"param": param,
                       "value": {"v": value, "tau": f"{tau:.6g}"}.get(param, phi),
                       "thetac_deg": th, "thetac_lo_deg": r[lo_col], "thetac_hi_deg": r[hi_col],
                       "phi": "" if param == "phi" else phi, "tau": f"{tau:.6g}",
                       "source": f"{os.path.basename(path)}:{p}={value}"}
                out.append(row)
    if not out:
        sys.exit("thetac_fit_rows: no rows")
    write_rows(a.out, out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
