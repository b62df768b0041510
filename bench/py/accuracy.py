"""What accuracy costs in time.

free_rod: dilute rods (400 in a 200 cm square, ~0.07 encounters per rod per
run) at tau = 0.16 s, the paper's capture time, where the noise per step is
largest; MSD and orientation correlation against the exact active-Brownian
results, as a function of dt (no contacts: iterations play no part).

trap: eta(t) of a smaller copy of the default scene (90-degree trap with
3 cm arms in a 6 cm periodic box, ~165 rods at fill 1.2, 100 s: the full
scene's dt/8 reference alone would take ~15 minutes on this shared machine)
against a reference run at dt/8 = 0.00125 s with 8/3 iterations, as a
function of dt and of the velocity/position iterations; the same seed
everywhere, so the difference is the integration error plus the divergence
of chaotic trajectories. The floor of that divergence: the default setting
(dt 0.01, 8/3) at another seed."""
import math
import os

from common import csv_rows, median, read_csv, run, say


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


def eta_series(ctx, tag, flags):
    """eta(t) of one abrods run, and its CPU time (the machine is shared)."""
    path = ctx.tmp(f"eta-{tag}.csv")
    c0 = os.times()
    run([ctx.bin("abrods"), "-q", *flags, "--output.timeseries", path], ctx.log)
    c1 = os.times()
    cpu = (c1.children_user + c1.children_system) - (c0.children_user + c0.children_system)
    rows = read_csv(path)
    return [float(r["eta[1]"]) for r in rows], cpu


def trap(ctx):
    dur = "4" if ctx.quick else "100"
    # --momentum-time must be >= dt even when overdamped (where it plays no part).
    base = ["--duration", dur, "--output.sample-every", "1", "--momentum-time", "1"]
    base += ["--trap.arm", "2", "--box.side", "4"] if ctx.quick else ["--trap.arm", "3", "--box.side", "6"]
    ref_dt = 0.01 / 8
    ref, ref_wall = eta_series(ctx, "ref", base + ["--dt", str(ref_dt)])
    settings = [(0.01, 8, 3), (0.02, 8, 3)] if ctx.quick else (
        [(dt, 8, 3) for dt in (0.02, 0.01, 0.005)] +
        [(dt, vi, pi) for dt in (0.02, 0.01) for vi, pi in ((2, 1), (16, 6))])
    out = [{"dt": ref_dt, "vel_it": 8, "pos_it": 3, "seed": 1, "eta_mean_abs_err": "0",
            "eta_final": f"{ref[-1]:.4f}", "wall_s": f"{ref_wall:.3f}", "role": "reference"}]
    eta_at_default = None
    for dt, vi, pi in settings:
        eta, wall = eta_series(ctx, f"{dt}-{vi}-{pi}", base + [
            "--dt", str(dt), "--velocity-iterations", str(vi), "--position-iterations", str(pi)])
        if (dt, vi, pi) == (0.01, 8, 3):
            eta_at_default = eta
        err = sum(abs(a - b) for a, b in zip(eta, ref)) / len(ref)
        say(f"trap dt={dt} it={vi}/{pi}: mean |d eta| {err:.4f}, {wall:.1f} s")
        out.append({"dt": dt, "vel_it": vi, "pos_it": pi, "seed": 1,
                    "eta_mean_abs_err": f"{err:.5f}", "eta_final": f"{eta[-1]:.4f}",
                    "wall_s": f"{wall:.3f}", "role": "setting"})
    # The chaos floor: the default setting, seed 2 against seed 1.
    if eta_at_default is None:
        eta_at_default, _ = eta_series(ctx, "seed1", base + ["--dt", "0.01"])
    other, wall = eta_series(ctx, "seed2", base + ["--dt", "0.01", "--seed", "2"])
    err = sum(abs(a - b) for a, b in zip(other, eta_at_default)) / len(eta_at_default)
    out.append({"dt": 0.01, "vel_it": 8, "pos_it": 3, "seed": 2,
                "eta_mean_abs_err": f"{err:.5f}", "eta_final": f"{other[-1]:.4f}",
                "wall_s": f"{wall:.3f}", "role": "seed floor"})
    return out
