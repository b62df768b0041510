#!/usr/bin/python3
"""Prints the work-precision CSV as a markdown table: for each problem and stepper, error and
RHS evaluations at tolerances 1e-3, 1e-6, 1e-9, 1e-12.

usage: summarize_work_precision.py CSV
"""
import csv
import sys

SHOWN = ["1e-03", "1e-06", "1e-09", "1e-12"]


def main(argv):
    if len(argv) != 2:
        sys.stderr.write(__doc__)
        return 2
    with open(argv[1], newline="") as f:
        rows = list(csv.DictReader(f))
    cell = {(r["problem"], r["stepper"], r["tol"]): r for r in rows}
    problems = list(dict.fromkeys(r["problem"] for r in rows))
    steppers = list(dict.fromkeys(r["stepper"] for r in rows))
    head = "| problem | stepper | " + " | ".join(f"tol {t}: err / RHS / ms" for t in SHOWN) + " |"
    print(head)
    print("|" + "---|" * (2 + len(SHOWN)))
    for p in problems:
        for s in steppers:
            out = []
            for t in SHOWN:
                r = cell.get((p, s, t))
                if r is None:
                    out.append("")
                elif r["status"] != "ok":
                    out.append(f"fails ({r['status']})")
                else:
                    ms = float(r["wall_s"]) * 1e3
                    out.append(f"{float(r['max_rel_err']):.1e} / {r['rhs_evals']} / {ms:.3g}")
            print(f"| {p} | {s} | " + " | ".join(out) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
