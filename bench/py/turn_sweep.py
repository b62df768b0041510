"""What holding fast-turning rods to the contact target costs (part
turn_sweep): engine.turn-sweep off, 0.1, 0.07 (the default), 0.05 and 0.02 cm on
three scenes, each a whole abrods run (placement included) with the overlaps
in its time series:

  dense   400 rods in a 6 cm periodic box (area fraction ~0.45), tau 1 s: each
          rod turns ~0.2 rad per step, its tip ~0.5 mm
  kick    the paper's box, 100 deg trap, kick noise with impact friction at
          epsilon 0.7 cm^-1 (persistence ~0.2 s), the noisiest point of (i2)
  trap    the default scene (90 deg, tau 20 s), where almost no step is split

Two rounds, the second in reverse order; cost = the process's CPU time. The
overlap is the largest 90th percentile and the deepest point over the samples
after the warm-up (the first third), not only at the end. "0.05 p1" and
"0.02 p1" run with engine.part-substeps 1 (ceil(substeps/k) substeps per part,
as builds before the key), the others with its default 8: what the floor on a
part's substeps costs and gives where steps are split into 4 or more parts."""
import csv
import io
import os
import re

from common import children_cpu, median, run, say
from report_util import load, table

SCENES = {
    "dense": (["--trap.enabled", "false", "--box.side", "6", "--count", "400", "--tau", "1"], 15.0),
    "kick": (["--trap.theta", "100", "--tau", "inf", "--kick-persistence", "friction",
              "--epsilon", "0.7"], 150.0),
    "trap": ([], 150.0),
}
SWEEPS = ["off", "0.1", "0.07", "0.05", "0.05 p1", "0.02", "0.02 p1"]
DT = 0.02  # every scene above runs at the default dt


def one(ctx, scene, sweep):
    flags, duration = SCENES[scene]
    if ctx.quick:
        duration = 0.4
        # A flag may be given once: the small scene's values replace the full one's.
        small = {"--count": "40", "--box.side": "3"} if scene == "dense" else {"--trap.arm": "2", "--box.side": "4"}
        flags = [small.get(flags[i - 1], f) if i % 2 else f for i, f in enumerate(flags)]
        flags += [x for k, v in small.items() if k not in flags for x in (k, v)]
    limit, _, part = sweep.partition(" p")
    if part:
        flags = flags + ["--engine.part-substeps", part]
    ts = ctx.tmp(f"turn_sweep_{scene}_{sweep.replace(' ', '_')}.csv")
    ld = f"{os.getloadavg()[0]:.2f}"
    c0 = children_cpu()
    text = run([ctx.bin("abrods"), "-q", *flags, "--duration", str(duration), "--engine.turn-sweep", limit,
                "--output.overlaps", "true", "--output.sample-every", "1" if duration > 1 else "0.2",
                "--output.timeseries", ts, "--threads", "1"], ctx.log)
    cpu = children_cpu() - c0
    rows = list(csv.DictReader(io.StringIO(open(ts).read())))
    late = [r for r in rows if float(r["time[s]"]) >= duration / 3] or rows
    rods = int(text.split("abrods: ")[1].split(" rods")[0])
    parts = float(text.split(" cm: ")[1].split(" Box2D")[0]) if "turn-sweep" in text else 1.0
    steps = round(duration / DT)
    return {"scene": scene, "turn_sweep_cm": sweep, "rods": rods, "duration_s": duration,
            "cpu_s": f"{cpu:.2f}", "box2d_steps_per_step": f"{parts:.3f}",
            "ns_cpu_per_rod_step": f"{1e9 * cpu / (rods * steps):.0f}",
            "rod_s_per_cpu_s": f"{rods * duration / cpu:.0f}",
            "p90_overlap_mm": f"{max(float(r['overlap_p90[mm]']) for r in late):.4f}",
            "max_overlap_mm": f"{max(float(r['overlap_max[mm]']) for r in late):.4f}",
            "load1_before": ld}


def measure(ctx):
    out = []
    order = [(s, w) for s in SCENES for w in SWEEPS]
    for r in range(1 if ctx.quick else 2):
        for scene, sweep in (order if r == 0 else order[::-1]):
            row = one(ctx, scene, sweep)
            row["round"] = r + 1
            out.append(row)
            say(f"turn_sweep {scene} {sweep} r{r + 1}: {row['cpu_s']} s CPU, deepest {row['max_overlap_mm']} mm")
    return out


def section(data):
    rows = load(data, "turn_sweep")
    if not rows:
        return []
    def med(scene, sweep, col):
        return median([float(r[col]) for r in rows if r["scene"] == scene and r["turn_sweep_cm"] == sweep])
    T = []
    for scene in SCENES:
        base = med(scene, "off", "cpu_s")
        for sweep in SWEEPS:
            if not any(r["scene"] == scene and r["turn_sweep_cm"] == sweep for r in rows):
                continue
            T.append({"scene": scene, "sweep": sweep,
                      "parts": f"{med(scene, sweep, 'box2d_steps_per_step'):.2f}",
                      "cost": f"{med(scene, sweep, 'cpu_s') / base:.2f}",
                      "ns": f"{med(scene, sweep, 'ns_cpu_per_rod_step'):.0f}",
                      "speed": f"{med(scene, sweep, 'rod_s_per_cpu_s'):.0f}",
                      "p90": f"{med(scene, sweep, 'p90_overlap_mm'):.3f}",
                      "max": f"{med(scene, sweep, 'max_overlap_mm'):.3f}"})
    xs = [float(r["load1_before"]) for r in rows]
    cmds = open(os.path.join(data, "turn_sweep.commands")).read().splitlines() \
        if os.path.exists(os.path.join(data, "turn_sweep.commands")) else []
    tmp = re.compile(r"/tmp/abrods-bench-[^/]+/")
    return ["### Fast-turning rods: what engine.turn-sweep costs", "",
            "Each scene is one whole `abrods` run per limit (placement included), overlaps in its time "
            "series: *dense*, 400 rods in a 6 cm periodic box (area fraction ~0.45) at tau = 1 s, 15 s "
            "(each rod turns ~0.2 rad per step, its tip ~0.5 mm); *kick*, the paper's box with a 100 deg "
            "trap and kick noise with impact friction at epsilon = 0.7 cm^-1 (persistence ~0.2 s), 150 s; "
            "*trap*, the default scene (90 deg, tau = 20 s), 150 s. The overlap columns are the worst of "
            "the samples (1 s apart) after the first third, not only the end. Two rounds, the second in "
            "reverse order; medians of the rounds; cost = the process's CPU time, relative to the same "
            f"scene unsplit. 1-minute load before the runs {min(xs):.2f}-{max(xs):.2f} (two sweeps ran "
            "beside them: the ratios, of runs alternated back to back, are the comparison, and a ratio within "
            "~10 % of 1 where no step was split is that load's noise). \"p1\": with "
            "`--engine.part-substeps 1` (each of k parts gets ceil(24/k) substeps, as builds before the "
            "key); the other rows at its default 8, which binds only where a step has 4 or more parts. "
            "`docs/data/bench/turn_sweep.csv`.", "",
            table(T, ["scene", "sweep", "parts", "cost", "ns", "speed", "p90", "max"],
                  ["scene", "turn-sweep (cm)", "Box2D steps per step", "CPU / off", "CPU ns / rod-step",
                   "rod-s / CPU-s", "p90 overlap (mm, worst sample)", "deepest (mm, worst sample)"]), "",
            "Commands (`docs/data/bench/turn_sweep.commands`, the temporary directory written $TMP; "
            "the second round repeats them in reverse):",
            "", "```", *dict.fromkeys(tmp.sub("$TMP/", c) for c in cmds if c), "```", ""]
