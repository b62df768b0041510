"""What each effect costs: the same scene with and without it, side by side.

Every variant runs once per round, rounds alternate the order, and the cost
is the median over rounds of (variant time / base time - 1) within a round,
so contention from other jobs on the machine mostly cancels."""
from common import median, run, csv_rows, say

# name, what changes, scene flags relative to the base (the default scene:
# periodic box, 90-degree trap, ~372 rods, tau 20 s, eta + bulk order each 1 s).
VARIANTS = [
    ("base", "default scene (models/periodic-19.3l.ini)", []),
    ("no rotational diffusion", "--tau inf: the effect is not created", ["--tau", "inf"]),
    ("+ translational diffusion", "--diffusion 1e-5 (cm^2/s)", ["--diffusion", "1e-5"]),
    ("translational diffusion D=0", "--diffusion 0: the effect is not created", ["--diffusion", "0"]),
    ("no trap", "bench/scenes/paper-notrap.ini, same rod count; eta not computed",
     ["-c", "@notrap", "--count", "@count"]),
    ("walls instead of periodic", "--box.type square: walls, no ghosts", ["--box.type", "square"]),
    ("observables every step", "--output.sample-every 0.02 (= dt)", ["--output.sample-every", "0.02"]),
    ("observables never", "--output.sample-every 1e6", ["--output.sample-every", "1e6"]),
    ("+ snapshots every 1 s", "--output.snapshot-every 1", ["--output.snapshot", "@xyz",
                                                            "--output.snapshot-every", "1"]),
    ("+ snapshots every 0.02 s", "--output.snapshot-every 0.02 (every step at dt 0.02; abrods refuses less than dt)",
     ["--output.snapshot", "@xyz", "--output.snapshot-every", "0.02"]),
    ("inertial, v = 0.34", "--dynamics inertial (propulsion as a force)", ["--dynamics", "inertial"]),
    ("inertial, v = 0", "--dynamics inertial --v 0: propulsion not created",
     ["--dynamics", "inertial", "--v", "0"]),
]


def measure(ctx):
    rounds = 1 if ctx.quick else 3
    warm, meas = ("0.2", "0.3") if ctx.quick else ("20", "10")
    count = None
    times = {name: [] for name, _, _ in VARIANTS}
    rods = {}
    for r in range(rounds):
        order = VARIANTS if r % 2 == 0 else list(reversed(VARIANTS))
        walls = {}
        for name, _, flags in order:
            flags = [ctx.scene("paper-notrap.ini") if f == "@notrap" else
                     str(count or 372) if f == "@count" else
                     ctx.tmp("snap.xyz") if f == "@xyz" else f for f in flags]
            cmd = [ctx.bin("bench-step"), *flags, "--threads", "1", "--bench.header", "1",
                   "--bench.warmup", warm, "--bench.measure", meas]
            if ctx.quick:  # a small trap and box: ~74 rods
                cmd += ["--trap.arm", "2", "--box.side", "4"]
            row = csv_rows(run(cmd, ctx.log if r == 0 else None))[0]
            if name == "base":
                count = int(row["rods"])
            walls[name] = float(row["ns_cpu_per_rod_step"])
            rods[name] = row["rods"]
        for name in walls:
            times[name].append(walls[name] / walls["base"])
        say(f"effects round {r + 1}/{rounds} done")
    out = []
    for name, what, _ in VARIANTS:
        out.append({"variant": name, "change": what, "rods": rods[name],
                    "time_vs_base": f"{median(times[name]):.4f}",
                    "min": f"{min(times[name]):.4f}", "max": f"{max(times[name]):.4f}",
                    "rounds": len(times[name])})
    return out
