#!/usr/bin/python3
"""theta_c against the kick strength epsilon, beside the paper's reading, from
abrods-thetac's CSVs (one row per epsilon): the plateau crossing with its
bootstrap interval and the half-filled angle with its Wilson crossings, each
where it exists; an epsilon with no threshold in the swept angles is drawn
as an arrow at the edge it lies beyond (trap filled at every angle: above
the widest; empty at every angle: below the narrowest). The top axis is the
free rod's persistence time at that epsilon, interpolated in log from the
measured mapping (docs/data/noise/kick_mapping.csv, kick-persistence =
friction).

  bench/experiments/thetac_eps_plot.py docs/data/sweeps/thetac_kick_strong.csv \\
      [more.csv ...] --range 60 140 --out docs/figures/thetac_epsilon.png

Each CSV's rows are kept apart (its file name in the legend), so that sweeps
of different builds or settings are never pooled.
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build"))  # abrods.analysis
from abrods.analysis.noise import KICK_MAPPING, persistence_of  # noqa: E402
from abrods.analysis.tables import number  # noqa: E402

def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv", nargs="+", help="abrods-thetac --out CSVs with param epsilon")
    ap.add_argument("--range", nargs=2, type=float, metavar=("LO", "HI"), required=True,
                    help="the swept angles (deg), where 'no threshold' arrows are drawn")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tau = persistence_of(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", KICK_MAPPING))
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    lo, hi = a.range
    tables = []
    for path in a.csv:
        with open(path) as f:
            rows = [r for r in csv.DictReader(f) if r.get("param") == "epsilon"]
        if not rows:
            sys.exit(f"thetac_eps_plot: {path}: no rows with param epsilon")
        tables.append((path, rows))
    eps = [float(r["value"]) for _, rows in tables for r in rows]
    span = max(max(eps) - min(eps), 0.1)
    ax.set_xlim(min(eps) - 0.1 * span, max(eps) + 0.1 * span)
    for k, (path, rows) in enumerate(tables):
        label = os.path.basename(path)
        # The two estimates of one epsilon side by side, not on top of each other.
        for key, fmt, shift, name in (("thetac", "o", -0.01 * span, "plateau"),
                                      ("thetac_end_filled", "s", 0.01 * span, "half filled")):
            xs, ys, err = [], [], [[], []]
            for r in rows:
                y = number(r[f"{key}_deg"])
                if y is None:
                    continue
                x = float(r["value"]) + shift
                ylo = number(r[f"{key}_lo_deg"])
                yhi = number(r[f"{key}_hi_deg"])
                xs.append(x)
                ys.append(y)
                err[0].append(y - ylo if ylo is not None else 0.0)
                err[1].append(yhi - y if yhi is not None else 0.0)
            if xs:
                ax.errorbar(xs, ys, yerr=err, fmt=fmt, capsize=3, color=f"C{k}",
                            mfc="white" if key == "thetac_end_filled" else None,
                            label=f"{label}: {name}")
        for r in rows:
            if number(r["thetac_deg"]) is None and number(r["thetac_end_filled_deg"]) is None:
                full = (number(r["eta_free"]) or 0.0) > 0.05
                edge = hi if full else lo
                ax.annotate("", xy=(float(r["value"]), edge + (6 if full else -6)),
                            xytext=(float(r["value"]), edge),
                            arrowprops=dict(arrowstyle="->", color=f"C{k}"))
    ax.plot([], [], ls="none", marker=r"$\uparrow$", color="0.3",
            label="no threshold in the swept angles: filled (↑) or empty (↓) at all")
    ax.axhspan(120, 125, color="0.85", zorder=0,
               label="paper: 120° (experiment), 125° (simulation), at ε = 0.1 cm⁻¹")
    ax.set_xlabel("kick strength ε (cm⁻¹), kick-persistence = friction")
    ax.set_ylabel("θ_c (deg)")
    ax.set_ylim(lo - 10, hi + 10)
    top = ax.secondary_xaxis("top")
    ticks = [t for t in ax.get_xticks() if not math.isnan(tau(t))]
    top.set_ticks(ticks)
    top.set_xticklabels([f"{tau(t):.2g}" for t in ticks])
    top.set_xlabel("free rod's persistence time τ (s)")
    ax.legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    from abrods.analysis.figures import save_figure
    save_figure(fig, a.out, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
