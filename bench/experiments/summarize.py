#!/usr/bin/python3
"""Prints the tables of docs/experiments/engine-2.4.1-record.md from the committed CSVs under
docs/data/sweeps (rerun after any experiment script to refresh them).

usage: bench/experiments/summarize.py [a|b|cd|e|f|g ...]   (default: all)
"""
import csv
import glob
import json
import math
import os
import subprocess
import sys
from collections import defaultdict

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(ROOT, "docs", "data", "sweeps")


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def mean_se(xs):
    m = sum(xs) / len(xs)
    if len(xs) < 2:
        return m, float("nan")
    v = sum((x - m) ** 2 for x in xs) / (len(xs) - 1)
    return m, math.sqrt(v / len(xs))


def eta_table(path, label, order=False):
    """eta per angle; with order, also the trapped rods' nematic S and smectic
    order (seed means of their late-time means)."""
    by, s_by, l_by = defaultdict(list), defaultdict(list), defaultdict(list)
    wall = []
    for r in rows(path):
        t = float(r["trap.theta"])
        by[t].append(float(r["eta_mean"]))
        if order:
            s_by[t].append(float(r["trap_nematic_mean"]))
            l_by[t].append(float(r["trap_smectic_mean"]))
        wall.append(float(r["wall_s"]))
    print(f"{label}\n")
    extra = " trap S | trap smectic Λ |" if order else ""
    print("| θ (deg) | η (mean ± s.e. over seeds; one seed: ± –) | seeds |" + extra)
    print("| --- | --- | --- |" + (" --- | --- |" if order else ""))
    for t in sorted(by):
        m, se = mean_se(by[t])
        e = "–" if math.isnan(se) else f"{se:.3f}"
        cols = f" {mean_se(s_by[t])[0]:.2f} | {mean_se(l_by[t])[0]:.2f} |" if order else ""
        print(f"| {t:g} | {m:.3f} ± {e} | {len(by[t])} |" + cols)
    return wall


def table_a():
    path = os.path.join(DATA, "eta_theta_19l.csv")
    if not os.path.exists(path):
        print("(a): no data yet")
        return
    wall = eta_table(path, "Periodic box 19.3ℓ:")
    wide = os.path.join(DATA, "eta_theta_39l.csv")
    if os.path.exists(wide):
        print()
        wall += eta_table(wide, "Periodic box 39ℓ (wide traps):")
    tc = os.path.join(DATA, "thetac_eta_theta_19l.csv")
    if os.path.exists(tc):
        thetac_line(tc)
    print(f"\n{len(wall)} runs in the two boxes, {sum(wall) / 60:.0f} min of run wall time in all (cores shared with other work).")


def thetac_line(path):
    r = rows(path)[0]
    print(f"\nθ_c = {r['thetac_deg']}° (95 % bootstrap interval {r['thetac_lo_deg']}–{r['thetac_hi_deg']}°); "
          f"trapped plateau η = {r['eta_trapped']}, free plateau η = {r['eta_free']}.")


def table_f():
    path = os.path.join(DATA, "eta_theta_bullet_19l.csv")
    if not os.path.exists(path):
        print("(f): no data yet")
        return
    wall = eta_table(path, "Bullet outline, periodic box 19.3ℓ:", order=True)
    thetac_line(os.path.join(DATA, "thetac_eta_theta_bullet_19l.csv"))
    print(f"\n{len(wall)} runs, {sum(wall) / 60:.0f} min of run wall time in all.")


def table_cd(name="thetac_vs_tau.csv"):
    path = os.path.join(DATA, name)
    if not os.path.exists(path):
        print(f"{name}: no data yet")
        return
    print("| τ (s) | D_r = 1/τ (1/s) | ε with the same D_r (cm⁻¹, kick model, peak) | θ_c (deg) | 95 % interval | η trapped / free |")
    print("| --- | --- | --- | --- | --- | --- |")
    v0 = 7.0 * 981.0 / (2 * math.pi * 200.0)  # a0 2 pi f, cm/s
    for r in sorted(rows(path), key=lambda r: float(r["value"])):
        tau = float(r["value"])
        eps = math.sqrt(2 * 200.0 / tau) / v0
        tc = r["thetac_deg"] or "none"
        iv = f"{r['thetac_lo_deg']}–{r['thetac_hi_deg']}" if r["thetac_lo_deg"] else "–"
        print(f"| {tau:g} | {1 / tau:.3g} | {eps:.3g} | {tc} | {iv} | {float(r['eta_trapped']):.2f} / {float(r['eta_free']):.2f} |")
    predict = os.path.join(ROOT, "build", "theory", "thetac-predict")
    for flags, what in ((["--fit-alpha"], "D_eff and α free"), (["--alpha", "2"], "α = 2 fixed"),
                        (["--alpha", "3"], "α = 3 fixed")):
        p = subprocess.run([predict, "fit", "--csv", path, "--format", "json"] + flags,
                           capture_output=True, text=True)
        if p.returncode != 0:
            print(f"\nFit ({what}): {p.stderr.strip()}")
            continue
        f = json.loads(p.stdout)
        num = lambda k, fmt: format(f[k], fmt) if isinstance(f.get(k), (int, float)) else "–"
        print(f"\nFit ({what}; φ = 0.1, v = 0.34 cm/s): D_eff = {num('deff', '.3g')} ± {num('deff_err', '.2g')} cm²/s, "
              f"α = {num('alpha', '.3g')} ± {num('alpha_err', '.2g')}, χ² = {num('chi2', '.1f')} for {f['dof']} degrees of freedom.")


def table_e():
    found = sorted(glob.glob(os.path.join(DATA, "sorting", "*_summary.csv")))
    if not found:
        print("(e): no data yet")
        return
    print("| run | rods at rest in the trap (persistent / other) | purity | bulk share | enrichment | rods in the trap region (persistent / other) | η |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for path in found:
        r = rows(path)[0]
        name = os.path.basename(path)[: -len("_summary.csv")]
        other = [k[len("n_rest_"):-len("_mean")] for k in r if k.startswith("n_rest_") and k.endswith("_mean") and k != "n_rest_A_mean"]
        o = other[0]
        a, b = float(r["n_rest_A_mean"]), float(r[f"n_rest_{o}_mean"])
        ta, tb = float(r["n_trap_A_mean"]), float(r[f"n_trap_{o}_mean"])
        bulk = 150.0 / 375.0
        purity = a / (a + b) if a + b > 0 else float("nan")
        print(f"| {name} | {a:.1f} / {b:.1f} | {purity:.3f} | {bulk:.2f} | {purity / bulk:.2f} | {ta:.1f} / {tb:.1f} | {float(r['eta_mean']):.3f} |")


def table_b():
    found = sorted(glob.glob(os.path.join(DATA, "long", "eta_t_*.csv")))
    if not found:
        print("(b): no data yet")
        return
    print("| θ (deg) | η over the last 900 s | largest η | time above η = 0.3 | trap S | trap smectic Λ | tilt (deg) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for path in found:
        rs = rows(path)
        t = [float(r["time[s]"]) for r in rs]
        e = [float(r["eta[1]"]) for r in rs]
        late = [x for s, x in zip(t, e) if s >= t[-1] - 900]
        dt = t[1] - t[0] if len(t) > 1 else 0
        m, _ = mean_se(late)
        th = os.path.basename(path)[len("eta_t_"):-4]
        order = []
        for col in ("trap_nematic[1]", "trap_smectic[1]", "trap_tilt[deg]"):
            v = [float(r[col]) for r in rs if col in r and float(r["time[s]"]) >= t[-1] - 900 and float(r[col]) >= 0]
            order.append(f"{sum(v) / len(v):.2f}" if v else "– (run predates the column)")
        print(f"| {th} | {m:.3f} | {max(e):.3f} | {sum(dt for x in e if x > 0.3):.0f} s | {' | '.join(order)} |")


def table_g():
    table_cd("thetac_vs_tau_bullet.csv")


parts = sys.argv[1:] or ["a", "b", "cd", "e", "f", "g"]
for p in parts:
    print(f"\n### ({p})\n")
    {"a": table_a, "b": table_b, "cd": table_cd, "e": table_e, "f": table_f, "g": table_g}[p]()
