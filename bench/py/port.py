"""The Box2D 2.4.1 -> v3.1.1 port, measured (docs/performance.md, issue
targets): each part one CSV, every run one process, one at a time, one
thread unless the part measures threads; the 1-minute load average before
each run is a column of its row.

The 2.4.1 baseline is the last pre-port commit 06ec24f built as a git
worktree (bench/run --baseline DIR, default /tmp/baseline/build; see
bench/README.md). Parts that compare the two alternate old and new runs.

port_trap     filled trap (default scene, 90 and 115 deg), v3 vs 2.4.1
port_longrun  the paper's 2700 s run at 115 deg, from a measured segment
port_bulk     bulk scaling in N at phi 0.1 and 0.4
port_threads  1 vs 2 threads, N = 1e4, phi 0.4 (wall time)
port_walls    periodic vs walled box at the same density
port_wp       work-precision grid on the filled default trap (dt, substeps,
              contact hertz, length units), eta for a few points"""
import os
import time

from common import children_cpu, csv_rows, read_csv, run, say, side_for, write_csv


def load1():
    return f"{os.getloadavg()[0]:.2f}"


def old_bin(ctx, name):
    return os.path.join(ctx.baseline, "src" if name == "abrods" else "bench", name)


def have_old(ctx):
    return (not ctx.quick) and os.path.exists(old_bin(ctx, "bench-step"))


def step_row(ctx, exe, flags, warm, meas):
    """One bench-step run -> its CSV row (dict) plus the load before it and
    the process's whole CPU and wall time (placement and warm-up included)."""
    ld = load1()
    c0, t0 = children_cpu(), time.monotonic()
    row = csv_rows(run([exe, *flags, "--bench.header", "1", "--bench.warmup", str(warm),
                        "--bench.measure", str(meas)], ctx.log))[0]
    row["process_cpu_s"] = f"{children_cpu() - c0:.2f}"
    row["process_wall_s"] = f"{time.monotonic() - t0:.2f}"
    row["load1_before"] = ld
    return row


def summary_overlaps(text):
    """(p90, max) overlap in mm and eta from abrods' summary lines (both engines print them)."""
    ov = text.split("overlap median ")[1]
    p90 = float(ov.split("90% ")[1].split(" cm")[0]) * 10
    mx = float(ov.split("max ")[1].split(" cm")[0]) * 10
    eta = text.split("eta = ")[1].split(" (")[0] if "eta = " in text else ""
    return p90, mx, eta


def abrods_run(ctx, exe, flags):
    ld = load1()
    c0 = children_cpu()
    text = run([exe, *flags], ctx.log)
    cpu = children_cpu() - c0
    p90, mx, eta = summary_overlaps(text)
    return {"p90": p90, "max": mx, "eta": eta, "cpu": cpu, "load": ld}


def quick_trap(ctx):
    return ["--trap.arm", "2", "--box.side", "4"] if ctx.quick else []


def rod_s(row, dt):
    return float(row["rods"]) * float(row["steps"]) * dt / float(row["cpu_s"])


def trap(ctx):
    """Filled trap: warm-up 120 s (the trap fills), 20 s measured; old and new
    alternate, two rounds."""
    warm, meas = (0.2, 0.2) if ctx.quick else (120, 20)
    rounds = 1 if ctx.quick else 2
    out = []
    for theta in ("90", "115"):
        flags = ["--trap.theta", theta, *quick_trap(ctx)]
        for r in range(rounds):
            engines = ["v3", "2.4.1"] if r % 2 == 0 else ["2.4.1", "v3"]
            for eng in engines:
                if eng == "2.4.1" and not have_old(ctx):
                    continue
                exe = ctx.bin("bench-step") if eng == "v3" else old_bin(ctx, "bench-step")
                row = step_row(ctx, exe, flags + (["--threads", "1"] if eng == "v3" else []), warm, meas)
                dt = meas / float(row["steps"])  # the build's default dt
                out.append({"engine": eng, "theta_deg": theta, "round": r + 1, "rods": row["rods"],
                            "steps": row["steps"], "dt": f"{dt:g}", "cpu_s": row["cpu_s"],
                            "ns_cpu_per_rod_step": row["ns_cpu_per_rod_step"],
                            "rod_s_per_cpu_s": f"{rod_s(row, dt):.1f}",
                            "p90_overlap_mm": row.get("p90_overlap_mm", ""),
                            "max_overlap_mm": row["max_overlap_mm"], "load1_before": row["load1_before"]})
                say(f"trap {theta} {eng} r{r + 1}: {row['ns_cpu_per_rod_step']} ns/rod-step")
        # The 2.4.1 bench-step has no p90 column: the same trajectory (same seed,
        # warm-up + measure steps) through its abrods, whose summary gives it.
        if have_old(ctx):
            o = abrods_run(ctx, old_bin(ctx, "abrods"), ["--trap.theta", theta, "--duration", str(warm + meas)])
            for row in out:
                if row["engine"] == "2.4.1" and row["theta_deg"] == theta:
                    row["p90_overlap_mm"] = f"{o['p90']:.5f}"
                    row["max_overlap_mm_summary"] = f"{o['max']:.5f}"
        n = abrods_run(ctx, ctx.bin("abrods"), ["--trap.theta", theta, "--duration", str(warm + meas),
                                                "--threads", "1", *quick_trap(ctx)])
        for row in out:
            if row["engine"] == "v3" and row["theta_deg"] == theta:
                row["max_overlap_mm_summary"] = f"{n['max']:.5f}"
    for row in out:
        row.setdefault("max_overlap_mm_summary", "")
    return out


def longrun(ctx):
    """--trap.theta 115: a bench-step run of 300 s warm-up + 300 s measured,
    on one thread and on two. 2700 s extrapolated as the whole process (0-600
    s, placement included) plus 7 x the measured 300-600 s segment (the trap
    is filled by then: the costliest state, so this does not flatter)."""
    warm, meas, total = (1, 1, 6) if ctx.quick else (300, 300, 2700)
    out = []
    for threads in ("1", "2"):
        row = step_row(ctx, ctx.bin("bench-step"), ["--trap.theta", "115", "--threads", threads,
                                                     *quick_trap(ctx)], warm, meas)
        k = (total - warm - meas) / meas
        out.append({"threads": threads, "rods": row["rods"], "simulated_s": warm + meas,
                    "process_cpu_s": row["process_cpu_s"], "process_wall_s": row["process_wall_s"],
                    "segment_cpu_s": row["cpu_s"], "segment_wall_s": row["wall_s"],
                    "segment_ns_cpu_per_rod_step": row["ns_cpu_per_rod_step"],
                    "segment_rod_s_per_cpu_s": row["rod_s_per_cpu_s"],
                    "p90_overlap_mm": row["p90_overlap_mm"], "max_overlap_mm": row["max_overlap_mm"],
                    "cpu_2700_s_extrapolated": f"{float(row['process_cpu_s']) + k * float(row['cpu_s']):.1f}",
                    "wall_2700_s_extrapolated": f"{float(row['process_wall_s']) + k * float(row['wall_s']):.1f}",
                    "load1_before": row["load1_before"]})
        say(f"long run threads {threads}: {out[-1]['cpu_2700_s_extrapolated']} s CPU, "
            f"{out[-1]['wall_2700_s_extrapolated']} s wall (2700 s, extrapolated)")
    return out


def bulk_flags(ctx, n, phi, box="periodic"):
    return ["-c", ctx.scene("bulk.ini"), "--count", str(n), "--box.side", f"{side_for(n, phi):.4f}",
            "--box.type", box]


def bulk(ctx):
    """Bulk scaling; N <= 1e4 two rounds alternating v3 / 2.4.1, 1e5 at phi
    0.1 once (v3 only: placing 1e5 rods takes the 2.4.1 build minutes)."""
    cases = ([(100, 0.1), (300, 0.4)] if ctx.quick else
             [(1000, 0.1), (1000, 0.4), (10000, 0.1), (10000, 0.4), (100000, 0.1)])
    out = []
    for r in range(1 if ctx.quick else 2):
        order = cases if r % 2 == 0 else list(reversed(cases))
        for n, phi in order:
            if n >= 100000 and r > 0:
                continue
            meas = 0.2 if ctx.quick else max(0.1, min(2.0, 2e6 / n * 0.01 / (4 if n >= 1e4 else 1)))
            engines = ["v3", "2.4.1"] if r % 2 == 0 else ["2.4.1", "v3"]
            for eng in engines:
                if eng == "2.4.1" and (not have_old(ctx) or n > 10000):
                    continue
                exe = ctx.bin("bench-step") if eng == "v3" else old_bin(ctx, "bench-step")
                row = step_row(ctx, exe, bulk_flags(ctx, n, phi) + (["--threads", "1"] if eng == "v3" else []),
                               0.2 if ctx.quick else 1, meas)
                out.append({"engine": eng, "n": n, "phi": phi, "round": r + 1, "steps": row["steps"],
                            "ns_cpu_per_rod_step": row["ns_cpu_per_rod_step"],
                            "rod_s_per_cpu_s": f"{rod_s(row, 0.01):.1f}",
                            "p90_overlap_mm": row.get("p90_overlap_mm", ""),
                            "max_overlap_mm": row["max_overlap_mm"], "bytes_per_rod": row["bytes_per_rod"],
                            "load1_before": row["load1_before"]})
                say(f"bulk N={n} phi={phi} {eng}: {row['ns_cpu_per_rod_step']} ns/rod-step")
    return out


def bulk_big(ctx):
    """N = 1e5 at phi 0.4, v3 only, once (a separate part: its placement is slow)."""
    n, phi = (300, 0.4) if ctx.quick else (100000, 0.4)
    row = step_row(ctx, ctx.bin("bench-step"), bulk_flags(ctx, n, phi) + ["--threads", "1"],
                   0.2 if ctx.quick else 1, 0.2 if ctx.quick else 0.1)
    return [{"engine": "v3", "n": n, "phi": phi, "round": 1, "steps": row["steps"],
             "ns_cpu_per_rod_step": row["ns_cpu_per_rod_step"], "rod_s_per_cpu_s": f"{rod_s(row, 0.01):.1f}",
             "p90_overlap_mm": row["p90_overlap_mm"], "max_overlap_mm": row["max_overlap_mm"],
             "bytes_per_rod": row["bytes_per_rod"], "load1_before": row["load1_before"],
             "process_cpu_s": row["process_cpu_s"], "process_wall_s": row["process_wall_s"]}]


def threads(ctx):
    """Wall time of the measured steps, --threads 1 vs 2, three rounds alternating."""
    n, phi = (300, 0.4) if ctx.quick else (10000, 0.4)
    out = []
    for r in range(1 if ctx.quick else 3):
        order = ["1", "2"] if r % 2 == 0 else ["2", "1"]
        for t in order:
            row = step_row(ctx, ctx.bin("bench-step"), bulk_flags(ctx, n, phi) + ["--threads", t],
                           0.2 if ctx.quick else 1, 0.2 if ctx.quick else 1)
            out.append({"threads": t, "n": n, "phi": phi, "round": r + 1, "steps": row["steps"],
                        "wall_s": row["wall_s"], "cpu_s": row["cpu_s"],
                        "ns_wall_per_rod_step": row["ns_per_rod_step"],
                        "ns_cpu_per_rod_step": row["ns_cpu_per_rod_step"],
                        "p90_overlap_mm": row["p90_overlap_mm"], "load1_before": row["load1_before"]})
            say(f"threads {t} r{r + 1}: {row['wall_s']} s wall")
    return out


def walls(ctx):
    """bulk.ini, 1000 rods, side 9.6 cm, 30 s (10 s warm-up + 20 s measured),
    periodic vs square, three rounds alternating."""
    n = 100 if ctx.quick else 1000
    side = "3" if ctx.quick else "9.6"
    warm, meas = (0.2, 0.2) if ctx.quick else (10, 20)
    out = []
    for r in range(1 if ctx.quick else 3):
        order = ["periodic", "square"] if r % 2 == 0 else ["square", "periodic"]
        for box in order:
            row = step_row(ctx, ctx.bin("bench-step"), ["-c", ctx.scene("bulk.ini"), "--count", str(n),
                                                         "--box.side", side, "--box.type", box,
                                                         "--threads", "1"], warm, meas)
            out.append({"box": box, "n": n, "side_cm": side, "round": r + 1,
                        "ns_cpu_per_rod_step": row["ns_cpu_per_rod_step"],
                        "rod_s_per_cpu_s": f"{rod_s(row, 0.01):.1f}",
                        "p90_overlap_mm": row["p90_overlap_mm"], "max_overlap_mm": row["max_overlap_mm"],
                        "load1_before": row["load1_before"]})
            say(f"walls {box} r{r + 1}: {row['ns_cpu_per_rod_step']} ns, p90 {row['p90_overlap_mm']} mm")
    return out


# (dt, substeps, contact hertz, length units); the defaults are 0.02, 24, auto, 10.
WP_GRID = ([(0.01, ss, "auto", 10) for ss in (4, 8, 16, 32)] +
           [(0.02, ss, "auto", 10) for ss in (4, 8, 16, 24, 32)] +
           # Length units 1 put the speculative distance at 0.02 mm: the step
           # bound then allows dt <= 0.0029 s at v = 0.34 cm/s.
           [(0.0025, 16, "auto", 1), (0.01, 16, "auto", 4), (0.0025, 4, "auto", 1), (0.01, 4, "auto", 4)] +
           [(0.01, 16, "60", 10), (0.02, 8, "25", 10)])
WP_ETA = [(0.01, 16, "auto", 10), (0.02, 8, "auto", 10), (0.02, 4, "auto", 10), (0.0025, 4, "auto", 1)]


def wp_flags(dt, ss, hz, lu):
    return ["--dt", str(dt), "--substeps", str(ss), "--contact.hertz", hz,
            "--engine.length-units", str(lu), "--threads", "1"]


def work_precision(ctx):
    """The filled default trap (90 deg), warm-up 120 s, 20 s measured, one
    run per setting; the 2.4.1 build at dt 0.01 and 0.02 (8/3 iterations) as
    the reference points. eta over t >= 150 s of a 300 s run (one seed) for
    a few settings and the 2.4.1 default. dt 0.04 is above abrods' bound at
    v 0.34 cm/s (0.0294 s at length units 10) and is left out."""
    warm, meas = (0.2, 0.2) if ctx.quick else (120, 20)
    grid = WP_GRID[:2] if ctx.quick else WP_GRID
    # Rows are kept in a partial CSV as they come, and a rerun resumes from it
    # (the part takes half an hour on a loaded machine).
    part = ctx.tmp("port_wp.partial.csv") if ctx.quick else os.path.join(ctx.data, "port_wp.partial.csv")
    out = read_csv(part) if os.path.exists(part) else []
    if os.path.exists(part + ".commands"):
        ctx.log[:0] = open(part + ".commands").read().splitlines()

    def keep():
        write_csv(part, out)
        with open(part + ".commands", "w") as f:
            f.write("\n".join(ctx.log) + "\n")

    def done(eng, dt, ss, hz, lu):
        return any(r["engine"] == eng and float(r["dt"]) == dt and str(r["substeps"]) == str(ss) and
                   str(r["hertz"]) == str(hz) and str(r["length_units"]) == str(lu) for r in out)

    if have_old(ctx):
        for dt in (0.01, 0.02):
            if done("2.4.1", dt, "8/3 it.", "", ""):
                continue
            row = step_row(ctx, old_bin(ctx, "bench-step"), ["--dt", str(dt)], warm, meas)
            o = abrods_run(ctx, old_bin(ctx, "abrods"), ["--dt", str(dt), "--duration", str(warm + meas)])
            out.append({"engine": "2.4.1", "dt": dt, "substeps": "8/3 it.", "hertz": "", "length_units": "",
                        "rods": row["rods"], "cpu_per_sim_s": f"{float(row['cpu_s']) / meas:.4f}",
                        "ns_cpu_per_rod_step": row["ns_cpu_per_rod_step"],
                        "rod_s_per_cpu_s": f"{rod_s(row, dt):.1f}",
                        "p90_overlap_mm": f"{o['p90']:.5f}", "max_overlap_mm": f"{o['max']:.5f}",
                        "eta_300s": "", "load1_before": row["load1_before"]})
            keep()
    for dt, ss, hz, lu in grid:
        if done("v3", dt, ss, hz, lu):
            continue
        row = step_row(ctx, ctx.bin("bench-step"), wp_flags(dt, ss, hz, lu) + quick_trap(ctx), warm, meas)
        out.append({"engine": "v3", "dt": dt, "substeps": ss, "hertz": hz, "length_units": lu,
                    "rods": row["rods"], "cpu_per_sim_s": f"{float(row['cpu_s']) / meas:.4f}",
                    "ns_cpu_per_rod_step": row["ns_cpu_per_rod_step"], "rod_s_per_cpu_s": row["rod_s_per_cpu_s"],
                    "p90_overlap_mm": row["p90_overlap_mm"], "max_overlap_mm": row["max_overlap_mm"],
                    "eta_300s": "", "load1_before": row["load1_before"]})
        say(f"wp dt={dt} ss={ss} hz={hz} lu={lu}: {out[-1]['cpu_per_sim_s']} CPU s/sim s, "
            f"p90 {row['p90_overlap_mm']} mm")
        keep()
    dur = "4" if ctx.quick else "300"
    runs = [("v3", st) for st in (WP_ETA[:1] if ctx.quick else WP_ETA)] + ([("2.4.1", None)] if have_old(ctx) else [])
    for eng, st in runs:
        sel = [r for r in out if r["engine"] == eng and (
            st is None and float(r["dt"]) == 0.01 or st is not None and done("v3", *st) and
            (float(r["dt"]), str(r["substeps"]), str(r["hertz"]), str(r["length_units"])) ==
            (st[0], str(st[1]), str(st[2]), str(st[3])))]
        if not sel or sel[0]["eta_300s"]:
            continue
        if eng == "v3":
            e = abrods_run(ctx, ctx.bin("abrods"), wp_flags(*st) + ["--duration", dur, *quick_trap(ctx)])
        else:
            e = abrods_run(ctx, old_bin(ctx, "abrods"), ["--duration", dur])
        sel[0]["eta_300s"] = e["eta"]
        keep()
        say(f"eta {eng} {st}: {e['eta']}")
    if not ctx.quick:
        os.remove(part)
        os.remove(part + ".commands")
    return out


PARTS = {"port_trap": trap, "port_longrun": longrun, "port_bulk": bulk, "port_bulk_big": bulk_big,
         "port_threads": threads,
         "port_walls": walls, "port_wp": work_precision}
