"""Speed against a fixed earlier build (docs/performance.md, "Speed against
c553049"): that build's bench-step and abrods (bench/run --base DIR, default
/tmp/abrods-c553049/build: `git archive c553049` built as in bench/README.md)
alternated with this one's, one run at a time, one thread; the 1-minute load
average before each run is a column of its row.

Three settings: the earlier build at its defaults (dt 0.02 s, 24 substeps);
this build at the same flags (the code's own gain, the same trajectory);
this build at FAST (the measured dt bound's step, docs/performance.md).

speed_trap     filled trap, 90 and 115 deg: warm-up 120 s, 20 s measured
speed_longrun  the paper's run, --trap.theta 115 --duration 2700, whole
speed_bulk     bulk.ini at N = 1e3, 1e4, 1e5 (phi 0.1 and 0.4), 1e6 (phi 0.1)
speed_bulk_1e5 two more rounds at N = 1e5, phi 0.1"""
import os

from common import children_cpu, say
from port import abrods_run, bulk_flags, quick_trap, step_row

# dt 0.04 s with 24 substeps: 0.04 s is above the sufficient condition's
# 0.0294 s at v = 0.34 cm/s, inside the measured bound (engine.dt-bound 1.5).
FAST = ["--dt", "0.04", "--substeps", "24", "--engine.dt-bound", "1.5"]
OLD = ["--dt", "0.02", "--substeps", "24"]


def base_bin(ctx, name):
    return os.path.join(ctx.base, "src" if name == "abrods" else "bench", name)


def settings(ctx):
    """(label, executable dir function, flags); the earlier build only where it exists."""
    out = []
    if os.path.exists(base_bin(ctx, "bench-step")) and not ctx.quick:
        out.append(("c553049", lambda n: base_bin(ctx, n), OLD))
    out.append(("new", ctx.bin, OLD))
    out.append(("new-fast", ctx.bin, FAST))
    return out


def dt_of(flags):
    return float(flags[flags.index("--dt") + 1])


def trap(ctx):
    """Filled trap, two rounds, the settings alternating (the second round reversed)."""
    warm, meas = (0.4, 0.4) if ctx.quick else (120, 20)
    out = []
    for theta in ("90", "115"):
        for r in range(1 if ctx.quick else 2):
            order = settings(ctx) if r % 2 == 0 else list(reversed(settings(ctx)))
            for label, exe, flags in order:
                row = step_row(ctx, exe("bench-step"),
                               ["--trap.theta", theta, "--threads", "1", *flags, *quick_trap(ctx)], warm, meas)
                out.append({"build": label, "theta_deg": theta, "round": r + 1, "rods": row["rods"],
                            "steps": row["steps"], "dt": dt_of(flags), "substeps": flags[3],
                            "cpu_s": row["cpu_s"], "ns_cpu_per_rod_step": row["ns_cpu_per_rod_step"],
                            "rod_s_per_cpu_s": row["rod_s_per_cpu_s"],
                            "p90_overlap_mm": row["p90_overlap_mm"], "max_overlap_mm": row["max_overlap_mm"],
                            "load1_before": row["load1_before"]})
                say(f"speed trap {theta} {label} r{r + 1}: {row['rod_s_per_cpu_s']} rod-s/CPU-s")
    return out


def longrun(ctx):
    """The paper's run whole, the earlier build at its defaults and this one at FAST."""
    dur = "6" if ctx.quick else "2700"
    out = []
    for label, exe, flags in settings(ctx):
        if label == "new":
            continue
        ld = f"{os.getloadavg()[0]:.2f}"
        c0 = children_cpu()
        o = abrods_run(ctx, exe("abrods"), ["--trap.theta", "115", "--duration", dur, "--threads", "1",
                                            *flags, *quick_trap(ctx)])
        cpu = children_cpu() - c0
        out.append({"build": label, "dt": dt_of(flags), "substeps": flags[3], "simulated_s": dur,
                    "process_cpu_s": f"{cpu:.1f}", "p90_overlap_mm": f"{o['p90']:.5f}",
                    "max_overlap_mm": f"{o['max']:.5f}", "eta": o["eta"], "load1_before": ld})
        say(f"speed longrun {label}: {cpu:.1f} s CPU")
    return out


def bulk(ctx):
    """bulk.ini (dt 0.01 s) at its defaults, the earlier build and this one
    alternating; N = 1e6 at phi 0.1 this build only, once."""
    cases = ([(100, 0.1), (300, 0.4)] if ctx.quick else
             [(1000, 0.1), (1000, 0.4), (10000, 0.1), (10000, 0.4), (100000, 0.1), (100000, 0.4)])
    out = []
    builds = [(lab, exe) for lab, exe, _ in settings(ctx) if lab != "new-fast"]
    for r in range(1 if ctx.quick else 2):
        order = builds if r % 2 == 0 else list(reversed(builds))
        for n, phi in cases:
            if n >= 100000 and r > 0:
                continue
            warm, meas = (0.1, 0.1) if ctx.quick else {1000: (1, 2), 10000: (1, 0.5), 100000: (0.3, 0.1)}[n]
            for label, exe in order:
                row = step_row(ctx, exe("bench-step"), bulk_flags(ctx, n, phi) + ["--threads", "1"], warm, meas)
                out.append(bulk_row(label, n, phi, r + 1, row))
                say(f"speed bulk N={n} phi={phi} {label}: {row['ns_cpu_per_rod_step']} ns/rod-step")
    if not ctx.quick:
        row = step_row(ctx, ctx.bin("bench-step"), bulk_flags(ctx, 1000000, 0.1) + ["--threads", "1"], 0.02, 0.03)
        out.append(bulk_row("new", 1000000, 0.1, 1, row))
        say(f"speed bulk N=1e6: {row['ns_cpu_per_rod_step']} ns/rod-step, {row['bytes_per_rod']} B/rod")
    return out


def bulk_1e5(ctx):
    """Two more rounds at N = 1e5, phi 0.1 (speed_bulk runs it once per
    build), the builds alternating, the first round this build first."""
    n, phi = (300, 0.1) if ctx.quick else (100000, 0.1)
    builds = [(lab, exe) for lab, exe, _ in settings(ctx) if lab != "new-fast"]
    out = []
    for r in range(1 if ctx.quick else 2):
        order = list(reversed(builds)) if r % 2 == 0 else builds
        for label, exe in order:
            row = step_row(ctx, exe("bench-step"), bulk_flags(ctx, n, phi) + ["--threads", "1"],
                           0.1 if ctx.quick else 0.3, 0.1)
            out.append(bulk_row(label, n, phi, r + 2, row))
            say(f"speed bulk N={n} phi={phi} {label} r{r + 2}: {row['ns_cpu_per_rod_step']} ns/rod-step")
    return out


def bulk_row(label, n, phi, rnd, row):
    return {"build": label, "n": n, "phi": phi, "round": rnd, "steps": row["steps"],
            "ns_cpu_per_rod_step": row["ns_cpu_per_rod_step"], "rod_s_per_cpu_s": row["rod_s_per_cpu_s"],
            "p90_overlap_mm": row["p90_overlap_mm"], "max_overlap_mm": row["max_overlap_mm"],
            "bytes_per_rod": row["bytes_per_rod"], "rss_peak_kb": row["rss_peak_kb"],
            "process_cpu_s": row["process_cpu_s"], "process_wall_s": row["process_wall_s"],
            "load1_before": row["load1_before"]}


PARTS = {"speed_trap": trap, "speed_longrun": longrun, "speed_bulk": bulk, "speed_bulk_1e5": bulk_1e5}
