"""The paper's long run and a 15-angle x 4-seed sweep on two cores.

long_run: abrods --trap.theta 115 --duration 2700 (quick: 20 s), wall time
from abrods' own summary. sweep: 15 angles x 4 seeds of the default scene,
each run an independent abrods process, through xargs -P1 and -P2 on a
subset to get the parallel speed-up, then the whole sweep with -P2."""
import os
import subprocess
import time

from common import say


def long_run(ctx):
    dur = "20" if ctx.quick else "2700"
    text = ctx.run_abrods(["--trap.theta", "115", "--duration", dur])
    wall = float(text.split(" s simulated in ")[1].split(" s")[0])
    rods = int(text.split("abrods: ")[1].split(" rods")[0])
    steps = round(float(dur) / 0.01)
    eta = text.split("eta = ")[1].split(" ")[0] if "eta = " in text else ""
    return [{"theta_deg": 115, "duration_s": dur, "rods": rods, "wall_s": f"{wall:.2f}",
             "mrod_steps_per_s": f"{rods * steps / wall / 1e6:.3f}", "eta_late_mean": eta}]


def xargs(ctx, jobs, procs, dur):
    lines = "\n".join(f"{th} {seed}" for th, seed in jobs)
    cmd = (f"xargs -P{procs} -L1 sh -c '{ctx.bin('abrods')} -q --trap.theta $0 --seed $1 "
           f"--duration {dur} >/dev/null'")
    ctx.log.append(f"printf '<theta seed lines>' | {cmd}")
    t0 = time.monotonic()
    subprocess.run(cmd, shell=True, input=lines, text=True, check=True)
    return time.monotonic() - t0


def sweep(ctx):
    angles = list(range(20, 161, 10))[:15]
    seeds = [1, 2, 3, 4]
    dur = "5" if ctx.quick else "300"
    jobs = [(a, s) for s in seeds for a in angles]
    sub = jobs[:2] if ctx.quick else jobs[:4]
    one = xargs(ctx, sub, 1, dur)
    two = xargs(ctx, sub, 2, dur)
    say(f"sweep subset: -P1 {one:.1f} s, -P2 {two:.1f} s")
    full = xargs(ctx, jobs[:4] if ctx.quick else jobs, 2, dur)
    return [{"runs": len(jobs) if not ctx.quick else 4, "duration_s": dur, "wall_s_P2": f"{full:.1f}",
             "subset_runs": len(sub), "subset_wall_P1": f"{one:.2f}", "subset_wall_P2": f"{two:.2f}",
             "speedup_P2": f"{one / two:.3f}", "cores": os.cpu_count()}]
