#!/usr/bin/python3
"""theta_c against the theory's v^2 tau, from both routes that change it: the
rod speed v at a fixed kick strength, and the kick strength epsilon (through
the free rod's persistence time tau) at a fixed speed. The theory,
theta_c = (phi v^2 tau / D_eff)^(1/(1+alpha)), says the two routes give one
curve at a fixed phi (one box and rod count), so that a threshold depends on
v and tau only through v^2 tau; this puts their thresholds on one axis.

Each input is an abrods-thetac CSV (param v or epsilon, one row per value)
with the other variable it holds fixed, as CSV:KEY=VALUE (v=0.34 for a sweep
of epsilon, epsilon=0.7 for a sweep of v). tau is the free rod's persistence
at epsilon with kick-persistence = friction, log-interpolated from the
measured mapping (docs/data/noise/kick_mapping.csv; thetac_eps_plot.py's).
A row without a threshold lies "above the range" when it has no free plateau
(eta_free > 0.05, as thetac_eps_plot.py reads it: the trap holds rods at every
angle swept, which is not every run filled) and "below the range" otherwise
(no trapped plateau).

--through SOURCE=VALUE names the row (its file's base name and its value)
through which the theory's curves are drawn: theta_c = theta_ref (v^2 tau /
v^2 tau_ref)^(1/(1+alpha)) for alpha = 2 and 3, its half-filled estimate as
theta_ref; each row gets the two predictions (a ratio: no D_eff or phi needed),
each with the range its reference's 95 % interval carries through.

  bench/experiments/thetac_v2tau.py docs/data/sweeps/thetac_kick_strong.csv:v=0.34 \\
      docs/data/sweeps/thetac_v_19l_table.csv:epsilon=0.7 --through thetac_kick_strong.csv=0.7 \\
      [--out docs/data/sweeps/thetac_v2tau.csv] [--plot docs/figures/thetac_v2tau.png --range 60 140]

Each CSV's rows are kept apart (its file name in the table and the legend),
so that sweeps of different step sizes or lengths are never pooled.
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.noise import KICK_MAPPING, persistence_of  # noqa: E402
from abrods.analysis.tables import number, write_rows  # noqa: E402


PARAMS = ("v", "epsilon")


def source(spec):
    """CSV:KEY=VALUE -> (path, fixed key, fixed value); exits naming the argument if malformed."""
    path, sep, fixed = spec.rpartition(":")
    key, eq, value = fixed.partition("=")
    if not sep or not eq or key not in PARAMS or number(value) is None or number(value) <= 0:
        sys.exit(f"thetac_v2tau: {spec!r}: give CSV:v=V or CSV:epsilon=E (a number > 0), the "
                 "variable the CSV's sweep holds fixed")
    if not os.path.exists(path):
        sys.exit(f"thetac_v2tau: {path}: no such file")
    return path, key, float(value)


def rows_of(path, fixed, value, tau):
    """The CSV's rows with v, epsilon, tau, v tau and v^2 tau; exits if its param is not the
    other variable."""
    with open(path) as f:
        table = list(csv.DictReader(f))
    swept = {r.get("param") for r in table}
    other = "epsilon" if fixed == "v" else "v"
    if swept != {other}:
        sys.exit(f"thetac_v2tau: {path}: its rows sweep {', '.join(sorted(map(str, swept)))}; with "
                 f"{fixed} fixed they must sweep {other}")
    out = []
    for r in table:
        point = {fixed: value, other: float(r["value"])}
        t = tau(point["epsilon"])
        if math.isnan(t):
            sys.exit(f"thetac_v2tau: {path}: epsilon {point['epsilon']:g} is outside the measured "
                     "mapping (docs/data/noise/kick_mapping.csv)")
        state = "threshold"
        if number(r["thetac_deg"]) is None and number(r["thetac_end_filled_deg"]) is None:
            full = (number(r["eta_free"]) or 0.0) > 0.05
            state = "above the range: no free plateau" if full else "below the range: no trapped plateau"
        out.append({"source": os.path.basename(path), "v": point["v"], "epsilon": point["epsilon"],
                    "tau_s": t, "v_tau_cm": point["v"] * t, "v2tau_cm2_per_s": point["v"] ** 2 * t,
                    "row": r, "state": state})
    return out


def interval(r, key):
    y = number(r[f"{key}_deg"])
    if y is None:
        return "-"
    lo, hi = number(r[f"{key}_lo_deg"]), number(r[f"{key}_hi_deg"])
    return f"{y:.0f}° [{lo:.0f}, {hi:.0f}]" if lo is not None and hi is not None else f"{y:.0f}°"


def predicted(r, alpha):
    """The theory's angle for a row with its range; beyond 180 deg a V has no opening left: the
    theory's 'traps at every angle'."""
    theta, lo, hi = (r[f"theory_alpha{alpha}{end}_deg"] for end in ("", "_lo", "_hi"))
    return f"{theta:.0f}° [{lo:.0f}, {hi:.0f}]" if hi <= 180 else ("> 180°" if lo > 180 else f"≥ {lo:.0f}°")


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv", nargs="+", metavar="CSV:KEY=VALUE")
    ap.add_argument("--through", required=True, metavar="SOURCE=VALUE",
                    help="the row the theory's curves go through: its CSV's base name and value")
    ap.add_argument("--out", help="CSV to write (the table's numbers, unrounded)")
    ap.add_argument("--plot", metavar="PNG")
    ap.add_argument("--range", nargs=2, type=float, metavar=("LO", "HI"),
                    help="the swept angles (deg), where the plot's no-threshold arrows go")
    a = ap.parse_args()
    if a.plot and not a.range:
        sys.exit("thetac_v2tau: --plot needs --range LO HI (the swept angles)")
    tau = persistence_of(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", KICK_MAPPING))
    rows = [r for spec in a.csv for r in rows_of(*source(spec), tau)]
    name, sep, value = a.through.partition("=")
    ref = [r for r in rows if sep and r["source"] == name and number(value) is not None
           and math.isclose(r["v" if r["row"]["param"] == "v" else "epsilon"], float(value))]
    if len(ref) != 1 or number(ref[0]["row"]["thetac_end_filled_deg"]) is None:
        sys.exit(f"thetac_v2tau: --through {a.through!r}: give SOURCE=VALUE naming one row of the "
                 "inputs (a CSV's base name and its value) that has a half-filled threshold")
    x_ref, theta_ref = ref[0]["v2tau_cm2_per_s"], float(ref[0]["row"]["thetac_end_filled_deg"])
    ref_lo, ref_hi = (number(ref[0]["row"][f"thetac_end_filled_{end}_deg"]) for end in ("lo", "hi"))
    if ref_lo is None or ref_hi is None:
        sys.exit(f"thetac_v2tau: --through {a.through!r}: that row's half-filled interval is open")
    for r in rows:
        for alpha in (2, 3):
            scale = (r["v2tau_cm2_per_s"] / x_ref) ** (1 / (1 + alpha))
            r[f"theory_alpha{alpha}_deg"] = theta_ref * scale
            r[f"theory_alpha{alpha}_lo_deg"], r[f"theory_alpha{alpha}_hi_deg"] = ref_lo * scale, ref_hi * scale
    rows.sort(key=lambda r: (r["v2tau_cm2_per_s"], r["source"]))
    print("| v²τ (cm²/s) | v (cm/s) | ε (cm⁻¹) | τ (s) | vτ (cm) | θ_c, half filled (95 %) | "
          "θ_c, plateaus (95 %) | state | theory α = 2 | theory α = 3 | source |")
    print("|" + " --- |" * 11)
    for r in rows:
        print(f"| {r['v2tau_cm2_per_s']:.4f} | {r['v']:g} | {r['epsilon']:g} | {r['tau_s']:.3g} | "
              f"{r['v_tau_cm']:.3f} | {interval(r['row'], 'thetac_end_filled')} | {interval(r['row'], 'thetac')} | "
              f"{r['state']} | {predicted(r, 2)} | {predicted(r, 3)} | {r['source']} |")
    print(f"thetac_v2tau: theory through {a.through} (v²τ {x_ref:.4f} cm²/s, θ_c {theta_ref:.1f}°, "
          "half filled)", file=sys.stderr)
    if a.out:
        keys = ("thetac_deg", "thetac_lo_deg", "thetac_hi_deg", "thetac_end_filled_deg", "thetac_end_filled_lo_deg",
                "thetac_end_filled_hi_deg", "seeds")
        write_rows(a.out, [{**{k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()
                               if k != "row"}, **{k: r["row"][k] for k in keys}} for r in rows])
    if a.plot:
        plot(rows, a.range, a.plot, x_ref, theta_ref)
    return 0


def plot(rows, span, path, x_ref, theta_ref):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    lo, hi = span
    sources = sorted({r["source"] for r in rows})
    for k, src in enumerate(sources):
        mine = [r for r in rows if r["source"] == src]
        for r in mine:
            x = r["v2tau_cm2_per_s"]
            y = number(r["row"]["thetac_end_filled_deg"])
            if y is not None:
                ylo, yhi = number(r["row"]["thetac_end_filled_lo_deg"]), number(r["row"]["thetac_end_filled_hi_deg"])
                ax.errorbar([x], [y], yerr=[[y - ylo], [yhi - y]], fmt="s", capsize=3, color=f"C{k}",
                            mfc="white")
            elif r["state"] != "threshold":
                full = r["state"].startswith("above")
                edge = hi if full else lo
                ax.annotate("", xy=(x, edge + (6 if full else -6)), xytext=(x, edge),
                            arrowprops=dict(arrowstyle="->", color=f"C{k}"))
        fixed = "v" if mine[0]["row"]["param"] == "epsilon" else "epsilon"
        ax.plot([], [], "s", mfc="white", color=f"C{k}",
                label=f"{src} ({fixed} = {mine[0][fixed]:g}, {mine[0]['row']['param']} swept)")
    xs = [r["v2tau_cm2_per_s"] for r in rows]
    grid = [min(xs) * (max(xs) / min(xs)) ** (i / 100) for i in range(101)]
    for alpha, ls in ((2, "--"), (3, ":")):
        ax.plot(grid, [theta_ref * (x / x_ref) ** (1 / (1 + alpha)) for x in grid], ls, color="0.4",
                label=f"theory, α = {alpha}, through θ_c {theta_ref:.0f}°")
    ax.plot([], [], ls="none", marker=r"$\uparrow$", color="0.3",
            label="no threshold in the swept angles: no free (↑) or no trapped (↓) plateau")
    ax.set_xscale("log")
    ax.set_xlabel("v²τ (cm²/s), τ the free rod's persistence")
    ax.set_ylabel("θ_c, half the runs filled (deg)")
    ax.set_ylim(lo - 10, hi + 10)
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    from abrods.analysis.figures import save_figure
    save_figure(fig, path, dpi=120)


if __name__ == "__main__":
    sys.exit(main())
