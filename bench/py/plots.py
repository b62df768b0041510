"""PNG figures for docs/performance.md (matplotlib, Agg backend)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def save(fig, ax, path, legend_size):
    """Legends and grids on every panel, then the PNG."""
    for a in ax:
        a.legend(fontsize=legend_size)
        a.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def scaling(rows, path):
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
    for phi, mark in (("0.1", "o"), ("0.4", "s")):
        sel = [r for r in rows if r["phi"] == phi]
        n = [int(r["n"]) for r in sel]
        ax[0].loglog(n, [float(r["ns_cpu_per_rod_step"]) for r in sel], mark + "-", label=f"phi = {phi}")
        ax[1].semilogx(n, [float(r["bytes_per_rod"]) for r in sel], mark + "-", label=f"phi = {phi}")
    ax[0].set_xlabel("rods N")
    ax[0].set_ylabel("CPU ns per rod-step")
    ax[0].axhline(333, color="gray", ls=":", lw=1)
    ax[0].text(110, 350, "target 3 M/s (phi 0.1)", fontsize=7, color="gray")
    ax[1].set_xlabel("rods N")
    ax[1].set_ylabel("peak RSS per rod (bytes)")
    ax[1].axhline(2048, color="gray", ls=":", lw=1)
    save(fig, ax, path, legend_size=8)


def work_precision(free, trap, path):
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
    x = [float(r["ns_per_rod_step"]) * 0.16 / float(r["dt"]) / 1e3 for r in free]
    ax[0].loglog(x, [max(1e-5, float(r["msd_max_rel_err"])) for r in free], "o-", label="MSD, max rel. error")
    ax[0].loglog(x, [float(r["msd_rel_se"]) for r in free], "k:", label="MSD noise, largest over lags (1 s.e.)")
    for r, xx in zip(free, x):
        ax[0].annotate(f"dt={r['dt']}", (xx, max(1e-5, float(r["msd_max_rel_err"]))), fontsize=6)
    ax[0].set_xlabel("wall per rod per tau (us)")
    ax[0].set_ylabel("error")
    ax[0].set_title("free rod, tau = 0.16 s", fontsize=9)
    settings = [r for r in trap if r["role"] == "setting"]
    groups = sorted({(r["substeps"], r["hertz"], r["length_units"]) for r in settings})
    for g, mark in zip(groups, "osv^<>dp"):
        sel = [r for r in settings if (r["substeps"], r["hertz"], r["length_units"]) == g]
        it = f"{g[0]} substeps, {g[1]} Hz, LU {g[2]}"
        xs = [float(r["wall_s_per_run"]) for r in sel]
        line, = ax[1].loglog(xs, [max(1e-4, float(r["eta_curve_err"])) for r in sel], mark + "-",
                             label=it)
        ax[1].loglog(xs, [float(r["eta_curve_floor"]) for r in sel], mark, mfc="none",
                     color=line.get_color(), alpha=0.6)
        for r in sel:
            ax[1].annotate(r["dt"], (float(r["wall_s_per_run"]), max(1e-4, float(r["eta_curve_err"]))),
                           fontsize=6)
    ax[1].plot([], [], "ko", mfc="none", alpha=0.6, label="noise floor of the seed means")
    ax[1].set_xlabel("wall time of one 100 s run (s)")
    ax[1].set_ylabel("mean |<eta(t)> - <eta_ref(t)>|")
    seeds = trap[0].get("seeds", "?")
    ax[1].set_title(f"small trap scene vs dt/8 ({seeds} seeds each)", fontsize=9)
    save(fig, ax, path, legend_size=7)


def port_work_precision(rows, path):
    """Overlap (p90 and max, mm) against speed (rod-seconds per CPU-second) on
    the filled default trap: v3 settings by dt and substeps, 2.4.1 in black."""
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    v3 = [r for r in rows if r["engine"] == "v3"]
    groups = sorted({(r["dt"], r["hertz"], r["length_units"]) for r in v3})
    for g, mark in zip(groups, "osv^<>dph"):
        sel = sorted([r for r in v3 if (r["dt"], r["hertz"], r["length_units"]) == g],
                     key=lambda r: int(r["substeps"]))
        lab = f"v3 dt {g[0]}, hertz {g[1]}, length units {g[2]}"
        for a, col in zip(ax, ("p90_overlap_mm", "max_overlap_mm")):
            xs = [float(r["rod_s_per_cpu_s"]) for r in sel]
            ys = [float(r[col]) for r in sel]
            a.loglog(xs, ys, mark + "-", label=lab)
            for r, x, y in zip(sel, xs, ys):
                a.annotate(f"{r['substeps']}", (x, y), fontsize=6, xytext=(2, 2), textcoords="offset points")
    for r in [r for r in rows if r["engine"] == "2.4.1"]:
        for a, col in zip(ax, ("p90_overlap_mm", "max_overlap_mm")):
            a.loglog([float(r["rod_s_per_cpu_s"])], [float(r[col])], "k*", ms=10)
            a.annotate(f"2.4.1 dt {r['dt']}", (float(r["rod_s_per_cpu_s"]), float(r[col])), fontsize=7,
                       xytext=(4, -10), textcoords="offset points")
    for a in ax:
        a.plot([], [], "k*", ms=10, label="2.4.1 (06ec24f), 8/3 iterations")
    ax[0].set_ylabel("overlap, 90th percentile (mm)")
    ax[1].set_ylabel("overlap, deepest (mm)")
    for a in ax:
        a.set_xlabel("simulated rod-seconds per CPU-second")
    ax[0].set_title("filled 90-degree trap, 372 rods (labels: substeps)", fontsize=9)
    ax[1].set_title("same runs", fontsize=9)
    save(fig, ax, path, legend_size=6)
