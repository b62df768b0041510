"""The paper's long run and a 15-angle x 4-seed sweep on two cores.

long_run: abrods --trap.theta 115 for 900 s of the 2700 (quick: 20 s), wall
and CPU time; a single run past ~10 minutes is not allowed on this shared
machine and abrods has no restart, so 2700 s is 3x the 900 s run: the trap
fills within the first few hundred seconds and a filled trap is the costly
state (see hotspots), so the extrapolation does not flatter.

sweep: 15 angles x 4 seeds of the default scene, each run an independent
abrods process through xargs: 8 of them timed on one core and on two.

sweep_full: the whole sweep at dt 0.02 s through scripts/abrods-sweep on two
cores, timed."""
import os
import subprocess
import time

from common import children_cpu, read_csv, say, summary_wall


def long_run(ctx):
    dur = "20" if ctx.quick else "900"
    c0 = children_cpu()
    text = ctx.run_abrods(["--trap.theta", "115", "--duration", dur,
                           "--output.timeseries", ctx.tmp("eta115.csv")])
    cpu = children_cpu() - c0
    wall = summary_wall(text)
    rods = int(text.split("abrods: ")[1].split(" rods")[0])
    steps = round(float(dur) / 0.01)
    eta = text.split("eta = ")[1].split(" ")[0] if "eta = " in text else ""
    eta_t = [(r["time[s]"], r["eta[1]"]) for r in read_csv(ctx.tmp("eta115.csv"))]
    marks = ", ".join(f"{float(t):g}:{float(e):.2f}" for t, e in eta_t[:: max(1, len(eta_t) // 9)])
    return [{"theta_deg": 115, "duration_s": dur, "rods": rods, "wall_s": f"{wall:.2f}",
             "cpu_s": f"{cpu:.2f}", "wall_2700_s_extrapolated": f"{wall * 2700 / float(dur):.1f}",
             "cpu_2700_s_extrapolated": f"{cpu * 2700 / float(dur):.1f}", "eta_t": marks,
             "mrod_steps_per_s": f"{rods * steps / wall / 1e6:.3f}", "eta_late_mean": eta}]


def xargs(ctx, jobs, procs, dur):
    """Runs the jobs through xargs -P procs; returns (wall, CPU of the runs)."""
    lines = "\n".join(f"{th} {seed}" for th, seed in jobs)
    cmd = (f"xargs -P{procs} -L1 sh -c '{ctx.bin('abrods')} -q --trap.theta $0 --seed $1 "
           f"--duration {dur} >/dev/null'")
    ctx.log.append(f"printf '{lines.replace(chr(10), ' / ')}' | {cmd}")
    c0, t0 = children_cpu(), time.monotonic()
    subprocess.run(cmd, shell=True, input=lines, text=True, check=True)
    return time.monotonic() - t0, children_cpu() - c0


def sweep(ctx):
    """The 60-run sweep is 20-50 CPU-minutes; measured here: 8 runs spread over
    the angles (a filled trap costs more than an empty one), each 60 s of the
    300 s, through xargs -P1 and then -P2 (the speed-up of two cores over
    one). Estimated: the sweep's wall time on two cores, x37.5 (8 -> 60 runs,
    60 s -> 300 s; the later, fuller part of a run costs more, so this is low)."""
    dur = "5" if ctx.quick else "60"
    # 150 degrees does not fit the default 8.685 cm box (the trap spans 8.8 cm).
    sub = [(20, 1), (40, 2), (60, 3), (80, 4), (100, 1), (110, 2), (120, 3), (140, 4)]
    wall1, _ = xargs(ctx, sub, 1, dur)
    wall2, cpu2 = xargs(ctx, sub, 2, dur)
    say(f"sweep subset: -P1 {wall1:.1f} s, -P2 {wall2:.1f} s wall")
    scale = 60 / len(sub) * 300 / float(dur)
    return [{"runs": 60, "duration_s": 300, "subset_runs": len(sub), "subset_duration_s": dur,
             "subset_wall_P1": f"{wall1:.2f}", "subset_wall_P2": f"{wall2:.2f}",
             "speedup_P2": f"{wall1 / wall2:.2f}", "subset_cpu_s": f"{cpu2:.2f}",
             "sweep_cpu_s_estimated": f"{cpu2 * scale:.0f}",
             "sweep_wall_s_two_cores_estimated": f"{wall2 * scale:.0f}", "cores": os.cpu_count()}]


def sweep_full(ctx):
    """The whole sweep, measured rather than estimated, at dt 0.02 s (the
    setting of the science sweeps, on the eta Pareto front of the accuracy
    study): 15 angles x 4 seeds of the default scene, 300 s each, through
    scripts/abrods-sweep --jobs 2. Its wall time is the target's number."""
    grid, seeds, dur = ("trap.theta=40,120", "1", "5") if ctx.quick else (
        "trap.theta=20:140:10,115,125", "4", "300")
    out = ctx.tmp("sweep_full.csv")
    sweep = os.path.join(os.path.dirname(ctx.bin("abrods")), "..", "..", "scripts", "abrods-sweep")
    cmd = [sweep, "--grid", grid, "--seeds", seeds, "--jobs", "2", "--quiet",
           "--binary", ctx.bin("abrods"), "--out", out, "--", "--dt", "0.02", "--duration", dur]
    ctx.log.append(" ".join(cmd))
    t0 = time.monotonic()
    subprocess.run(cmd, check=True, capture_output=True, text=True)
    wall = time.monotonic() - t0
    rows = read_csv(out)
    run_wall = sum(float(r["wall_s"]) for r in rows)
    say(f"sweep (dt 0.02): {len(rows)} runs in {wall:.0f} s wall")
    return [{"runs": len(rows), "duration_s": dur, "dt": 0.02, "jobs": 2, "wall_s": f"{wall:.1f}",
             "sum_of_run_walls_s": f"{run_wall:.1f}", "busy_cores": f"{run_wall / wall:.2f}"}]
