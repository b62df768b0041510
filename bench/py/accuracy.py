"""What accuracy costs in time.

free_rod: dilute rods (400 in a 200 cm square, ~0.07 encounters per rod per
run) at tau = 0.16 s, the paper's capture time, where the noise per step is
largest; MSD and orientation correlation against the exact active-Brownian
results, as a function of dt (no contacts: substeps play no part).

trap: eta(t) of a smaller copy of the default scene (90-degree trap with
3 cm arms in a 6 cm periodic box, ~165 rods at fill 1.2, 100 s: the full
scene's dt/8 reference alone would take ~15 minutes on this shared machine)
against a reference run at dt/8 = 0.00125 s with 16 substeps, as a
function of dt, of Box2D's substeps, of the contact stiffness (--contact.hertz)
and of the length units (--engine.length-units), six seeds per setting (the
same six everywhere). Trajectories are chaotic, so settings are
compared through their seed means: of the eta(t) curve (with the noise floor
that the seed-to-seed spread alone would give) and of eta over the last half."""
import math
from concurrent.futures import ThreadPoolExecutor

from common import csv_rows, read_csv, run, say, summary_wall


def free_rod(ctx):
    # dt is bounded at 0.0206 s at v = 0.34 cm/s (a fifth of the tip width per step).
    dts = [0.005, 0.01, 0.02] if ctx.quick else [0.0025, 0.005, 0.01, 0.02]
    dur = "2" if ctx.quick else "40"
    count = "50" if ctx.quick else "400"
    out = []
    for dt in dts:
        cmd = [ctx.bin("bench-free-rod"), "-c", ctx.scene("bulk.ini"), "--box.type", "square",
               "--box.side", "200", "--count", count, "--tau", "0.16", "--dt", str(dt),
               "--duration", dur, "--momentum-time", "1", "--bench.origin-every", "0.25",
               "--bench.lags", "0.04,0.08,0.16,0.32,0.64"]
        rows = csv_rows(run(cmd, ctx.log))
        msd_err = max(abs(float(r["msd"]) / float(r["msd_exact"]) - 1) for r in rows)
        msd_se = max(float(r["msd_se"]) / float(r["msd_exact"]) for r in rows)
        corr_err = max(abs(float(r["corr"]) - float(r["corr_exact"])) for r in rows)
        corr_se = max(float(r["corr_se"]) for r in rows)
        rs = float(rows[0]["rod_steps"])
        wall = float(rows[0]["wall_s"])
        say(f"free rod dt={dt}: MSD err {msd_err:.4f} (se {msd_se:.4f})")
        out.append({"dt": dt, "msd_max_rel_err": f"{msd_err:.5f}", "msd_rel_se": f"{msd_se:.5f}",
                    "corr_max_abs_err": f"{corr_err:.5f}", "corr_se": f"{corr_se:.5f}",
                    "wall_s": f"{wall:.3f}", "ns_per_rod_step": f"{1e9 * wall / rs:.1f}",
                    "wall_per_sim_s_per_rod_us": f"{1e6 * wall / float(dur) / float(count):.3f}"})
    return out


def eta_run(ctx, tag, flags):
    """One abrods run: eta(t), the wall time of its steps and the
    90th-percentile overlap (mm) that its summary reports."""
    path = ctx.tmp(f"eta-{tag}.csv")
    out = run([ctx.bin("abrods"), "-q", *flags, "--output.timeseries", path], ctx.log)
    # Runs go two at a time on the two cores, so each run's cost is the wall
    # time of its steps that abrods reports (placement excluded).
    wall = summary_wall(out)
    p90 = float(out.split("overlap median ")[1].split("90% ")[1].split(" cm")[0]) * 10.0
    rows = read_csv(path)
    return [float(r["eta[1]"]) for r in rows], wall, p90


def trap(ctx):
    """eta(t) over several seeds per setting against the dt/8 reference."""
    dur = "4" if ctx.quick else "100"
    seeds = 2 if ctx.quick else 6
    # --momentum-time must be >= dt even when overdamped (where it plays no part).
    base = ["--duration", dur, "--output.sample-every", "1", "--momentum-time", "1"]
    base += ["--trap.arm", "2", "--box.side", "4"] if ctx.quick else ["--trap.arm", "3", "--box.side", "6"]
    ref_dt = 0.01 / 8
    # (dt, substeps, contact hertz, length units); the defaults are 16, auto, 10.
    settings = [(ref_dt, 16, "auto", 10)] + ([(0.01, 16, "auto", 10), (0.02, 4, "auto", 10)] if ctx.quick else (
        [(dt, 16, "auto", 10) for dt in (0.02, 0.01, 0.005)] +
        [(dt, ss, "auto", 10) for dt in (0.02, 0.01) for ss in (4, 32)] +
        [(0.01, 16, "30", 10), (0.01, 16, "auto", 1)]))
    jobs = [(st, seed) for st in settings for seed in range(1, seeds + 1)]

    def one(job):
        (dt, ss, hz, lu), seed = job
        return job, eta_run(ctx, f"{dt}-{ss}-{hz}-{lu}-{seed}", base + [
            "--dt", str(dt), "--substeps", str(ss), "--contact.hertz", str(hz),
            "--engine.length-units", str(lu), "--threads", "1", "--seed", str(seed)])

    # Two at a time on the two cores; each run's cost is its own wall clock.
    with ThreadPoolExecutor(max_workers=2) as pool:
        results = dict(pool.map(one, jobs))
    late = int(0.5 * float(dur))

    def stats(st):
        runs = [results[(st, s)] for s in range(1, seeds + 1)]
        curves = [r[0] for r in runs]
        n = min(len(c) for c in curves)
        mean = [sum(c[t] for c in curves) / seeds for t in range(n)]
        var = [sum((c[t] - mean[t]) ** 2 for c in curves) / (seeds - 1) for t in range(n)]
        lates = [sum(c[late:n]) / (n - late) for c in curves]
        lm = sum(lates) / seeds
        lse = math.sqrt(sum((x - lm) ** 2 for x in lates) / (seeds - 1) / seeds)
        return {"mean": mean, "var": var, "late": lm, "late_se": lse,
                "wall": sum(r[1] for r in runs) / seeds, "p90": sum(r[2] for r in runs) / seeds}

    ref = stats(settings[0])
    out = []
    for st in settings:
        s = stats(st)
        n = min(len(s["mean"]), len(ref["mean"]))
        err = sum(abs(s["mean"][t] - ref["mean"][t]) for t in range(n)) / n
        # E|x| of a zero-mean Gaussian difference of two seed means, averaged over t.
        floor = sum(math.sqrt(2 / math.pi * (s["var"][t] + ref["var"][t]) / seeds) for t in range(n)) / n
        dt, ss, hz, lu = st
        say(f"trap dt={dt} substeps={ss} hertz={hz} length-units={lu}: mean |d eta(t)| {err:.4f} (floor {floor:.4f}), late eta "
            f"{s['late']:.3f} +- {s['late_se']:.3f}, {s['wall']:.1f} s")
        out.append({"dt": dt, "substeps": ss, "hertz": hz, "length_units": lu, "seeds": seeds,
                    "role": "reference" if st == settings[0] else "setting",
                    "eta_curve_err": f"{err:.4f}", "eta_curve_floor": f"{floor:.4f}",
                    "eta_late": f"{s['late']:.4f}", "eta_late_se": f"{s['late_se']:.4f}",
                    "eta_late_diff": f"{s['late'] - ref['late']:+.4f}",
                    "eta_late_diff_se": f"{math.hypot(s['late_se'], ref['late_se']):.4f}",
                    "overlap_p90_mm": f"{s['p90']:.4f}", "wall_s_per_run": f"{s['wall']:.2f}"})
    return out
