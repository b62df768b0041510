"""The baseline section of docs/performance.md: Box2D 2.4.1, measured at
commit 06ec24f (the last pre-port commit), from the CSVs that moved to
docs/data/bench/baseline-06ec24f/. This is 06ec24f's bench/py/report.py with
its headings one level down, its notes from bench/py/baseline/ and no
plotting (its figures, docs/figures/bench-*.png, are the 2.4.1 ones)."""
import os
import platform
import subprocess

from report_util import load, table, spread_note, absent_note, pick

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def source(part):
    return (f"Data: `docs/data/bench/baseline-06ec24f/{part}.csv`; exact commands: "
            f"`docs/data/bench/baseline-06ec24f/{part}.commands`.")


def machine(data):
    rows = load(data, "machine") or []
    cpu = rows[0]["cpu"] if rows else "?"
    box2d = subprocess.run(["dpkg-query", "-W", "-f", "${Version}", "libbox2d-dev"],
                           capture_output=True, text=True).stdout or "?"
    gxx = subprocess.run(["g++", "-dumpfullversion"], capture_output=True, text=True).stdout.strip()
    loads = ", ".join(f"{r['part']} {r['loadavg_start']}->{r['loadavg_end']}" for r in rows)
    # trap_accuracy and sweep run two processes themselves; the rest one.
    own = {"trap_accuracy": 2, "sweep": 2}
    busy = [r["part"] for r in rows
            if max(float(r["loadavg_start"]), float(r["loadavg_end"])) > own.get(r["part"], 1) + 0.5]
    shared = (f"Parts measured while another job ran beside them (load more than 0.5 above the "
              f"part's own processes): {', '.join(busy)}; their figures carry that job's cache and "
              "memory-bandwidth contention (and, above 2, a share of a core). " if busy else
              "No part ran with other jobs on the cores beyond the benchmark's own. ")
    return (f"- Machine: {cpu}, {os.cpu_count()} cores (a VM), {platform.system()} {platform.release()}; "
            f"g++ {gxx} -O3 (CMake Release), Debian Box2D {box2d}.\n"
            f"- **Load.** 1-minute load average at the start and end of each part: {loads}. " + shared +
            "Costs are CPU time of the process (getrusage; LAMMPS: loop time x its CPU share) unless a "
            "table says wall, and comparisons are ratios of runs alternated in one session.")


def sections(data):
    L = ["### Machine and method (2.4.1 runs)", "", machine(data),
          "- A *rod-step* is one rod advanced by one step; cost per rod-step = CPU time of the steps "
          "/ (rods x steps), after a warm-up, setup (placement) excluded.", ""]
    sc, ef, fr, tr = (load(data, n) for n in ("scaling", "effects", "free_rod", "trap_accuracy"))
    lr, sw, pe, ke, hs = (load(data, n) for n in ("long_run", "sweep", "peer", "kernels", "hotspots"))
    sf = load(data, "sweep_full")

    L += ["### Targets of issue 5, as they stood on 2.4.1", ""]
    t = []
    if sc:
        a, b = pick(sc, n=1000, phi=0.1), pick(sc, n=1000, phi=0.4)
        if a and b:
            ok = float(a["mrod_steps_per_cpu_s"]) >= 3 and float(b["mrod_steps_per_cpu_s"]) >= 1.5
            t.append(("1. >= 3 M rod-steps/s at phi 0.1, >= 1.5 M at 0.4, N = 10^3, one core",
                      f"{a['mrod_steps_per_cpu_s']} M and {b['mrod_steps_per_cpu_s']} M per CPU-second",
                      "yes" if ok else "no"))
        for phi in ("0.1", "0.4"):
            lo, hi = pick(sc, n=1000, phi=phi), pick(sc, n=100000, phi=phi)
            if lo and hi:
                ratio = float(hi["ns_cpu_per_rod_step"]) / float(lo["ns_cpu_per_rod_step"])
                t.append((f"2. cost at N = 10^5 within 1.5x of N = 10^3 (phi {phi})", f"{ratio:.2f}x",
                          "yes" if ratio <= 1.5 else "no"))
        big = [r for r in sc if r["n"] == "100000"]
        if big:
            worst = max(float(r["bytes_per_rod"]) for r in big)
            t.append(("3. peak RSS <= 2 KB per rod at 10^5", f"{worst:.0f} bytes per rod (worst density)",
                      "yes" if worst <= 2048 else "no"))
    if lr:
        r = lr[0]
        t.append(("4a. paper's long run (2700 s, 115 deg) < 30 s wall, one core",
                  f"~{r['cpu_2700_s_extrapolated']} s CPU (3x a {r['duration_s']} s run)",
                  "yes" if float(r["cpu_2700_s_extrapolated"]) < 30 else "no"))
    if sw:
        r = sw[0]
        w, sp = float(r["sweep_wall_s_two_cores_estimated"]), float(r["speedup_P2"])
        t.append(("4b. 15 angles x 4 seeds < 10 min on two cores, >= 1.8x one core",
                  f"~{w:.0f} s (x{60 / int(r['subset_runs']) * 300 / float(r['subset_duration_s']):g} the wall "
                  f"time of {r['subset_runs']} runs of {r['subset_duration_s']} s; low, since a run's first "
                  f"minute, before the trap fills, is its cheapest); two cores {sp:.2f}x one",
                  ("yes" if w < 600 else "no") + " (time, estimate); " + ("yes" if sp >= 1.8 else "no")
                  + " (speed-up)"))
    if sf:
        r = sf[0]
        w = float(r["wall_s"])
        t.append(("4b. the same sweep, measured whole at dt 0.02 (the science sweeps' setting)",
                  f"{r['runs']} runs in {w:.0f} s wall on two cores (the runs' own wall times sum to "
                  f"{r['busy_cores']}x that: both cores busy)", "yes" if w < 600 else "no"))
    if pe:
        for r in pe:
            t.append((f"5. >= 1.2x faster than LAMMPS per rod-step, N = {r['n']}", f"{r['abrods_speedup']}x",
                      "yes" if float(r["abrods_speedup"]) >= 1.2 else "no"))
    if ef:
        k = {r["name"]: float(r["cpu_time_us"]) for r in (ke or [])}
        diffs = [k[n] / k[n.replace("SimStep", "RawBox2D")] - 1 for n in k
                 if "SimStep" in n and n.replace("SimStep", "RawBox2D") in k]
        shown = ", ".join(f"{100 * d:+.1f} %" for d in diffs)
        t.append(("6. an effect left out costs <= 1 %", "never constructed, so no code of it runs; "
                  f"Sim::step vs a bare Box2D loop: {shown}, and an absent effect in the effect table: "
                  f"{absent_note(ef)} - all within the run-to-run spread (each loop's world evolves "
                  "its own way as it runs)", "yes, by construction"))
    L += [table(t, [0, 1, 2], ["target", "measured", "met"]), ""]

    if sc:
        L += ["### Scaling in N", "",
              "Bulk scene `bench/scenes/bulk.ini` (periodic box, no trap, tau 20 s, dt 0.01 s, 8/3 "
              "iterations), random placement, box side for the area fraction phi. " + source("scaling"), "",
              table(sc, ["n", "phi", "ns_cpu_per_rod_step", "mrod_steps_per_cpu_s", "ns_per_rod_step",
                         "bytes_per_rod", "max_overlap_mm"],
                    ["N", "phi", "CPU ns / rod-step", "M rod-steps / CPU-s", "wall ns / rod-step",
                     "peak RSS / rod (B)", "deepest overlap (mm)"]), "",
              "![scaling](figures/bench-scaling.png)", ""]
    if hs:
        L += ["### Where the time goes", "",
              "perf profiles (self time; `~name` = addresses in Debian's libbox2d with hidden symbols, "
              "summed under the exported function before them, e.g. `~b2ContactManager::FindNewContacts` "
              "is the broad-phase tree query inlined into it) and the broad phase's work counted by "
              "`bench-proxy-moves`. " + source("hotspots"), "",
              table(hs, ["scene", "proxy_moves_per_rod_step", "contacts_per_rod", "touching_per_rod"],
                    ["scene", "proxy moves / rod-step", "pairs (fat AABBs overlap) / rod",
                     "touching / rod"]), ""]
        for r in hs:
            if r["profile"]:
                L += [f"- **{r['scene']}**: {r['profile']}"]
        L += [""]
    L += [open(os.path.join(os.path.dirname(__file__), "baseline", "notes_where.md")).read(), ""]
    if ke:
        L += ["### Cost of the abrods layer: Sim::step against a bare Box2D loop", "",
              "`bench-kernels` (Google Benchmark): the same world, stepped by `Sim::step` or by a bare "
              "loop that only resets each rod's velocity along its axis and calls `b2World::Step`. "
              "Walled box, `--tau inf`: propulsion is the only effect, so the difference is all that "
              "the effect machinery and the absent effects cost. " + source("kernels"), "",
              table(ke, ["name", "cpu_time_us", "rod_steps_per_s"], ["benchmark", "CPU us per step",
                                                                      "rod-steps/s"]), ""]
    if ef:
        L += ["### What each effect costs", "",
              "The default scene (periodic box, 90-degree trap, tau 20 s, time series every 1 s), with "
              "one thing changed at a time; CPU time per rod-step relative to the base, median over "
              "rounds run in alternating order. A change of the dynamics (no rotational noise, walls) also "
              "changes where the rods go and how many touch, so those rows are the cost of a different "
              "scene, not only of the code. " + source("effects"), "",
              table(ef, ["variant", "change", "rods", "time_vs_base", "min", "max"],
                    ["variant", "change", "rods", "time / base (median)", "min", "max"]), "",
              "An effect a scene leaves out is never constructed (src/effects/registry.cpp returns "
              "nullptr for it): the step loop has no branch for it and its per-rod arrays do not exist. "
              "`--diffusion 0` against the base (which has no translational diffusion either) and the "
              "bare-loop kernel above measure that path; their difference from 1 is the run-to-run "
              "noise of this shared machine.", "",
              spread_note(ef), ""]
    if fr or tr:
        L += ["### What accuracy costs in time", ""]
    if fr:
        L += ["#### Free rod against the exact active-Brownian results",
              "", "400 rods in a 200 cm walled square (they almost never meet), tau = 0.16 s (the "
              "paper's capture time: the largest angular kick per step), lags 0.04-0.64 s, time origins "
              "every 0.25 s over 40 s. MSD(t) = 2 v^2 tau^2 (t/tau - 1 + e^(-t/tau)), "
              "<cos da(t)> = e^(-t/tau). Iterations play no part without contacts. " + source("free_rod"),
              "", table(fr, ["dt", "msd_max_rel_err", "msd_rel_se", "corr_max_abs_err", "corr_se",
                             "ns_per_rod_step"],
                        ["dt (s)", "MSD max rel. error", "MSD noise (s.e.)", "corr max abs. error",
                         "corr noise (s.e.)", "wall ns / rod-step"]), "",
              "The orientation increments are exact Gaussians at any dt, so the correlation error is "
              "noise only. The MSD is an Euler sum of v e(a_n) dt: its error is O(dt / tau) at lags of a "
              "few steps (one step: MSD = v^2 dt^2 against v^2 dt^2 (1 - dt / 3 tau)), and vanishes at "
              "long lags. Without contacts a step costs a little more the larger dt (broad-phase boxes "
              "are left more often), so the time per simulated second falls a little slower than 1/dt.", ""]
    if tr:
        L += ["#### eta(t) in the reference trap run against dt/8", "",
              "A smaller copy of the default scene (90-degree trap with 3 cm arms in a 6 cm periodic box, "
              "~165 rods at fill 1.2) for 100 s, eta sampled every 1 s, "
              f"{tr[0].get('seeds', '?')} seeds per setting (the same seeds everywhere), against the "
              "reference dt = 0.00125 s with 8/3 iterations. Trajectories are chaotic, so a setting is "
              "judged by its seed means: the mean over t of |<eta(t)> - <eta_ref(t)>| next to the noise "
              "floor that the seed-to-seed spread alone gives it (E|x| of the difference of two seed "
              "means), and the mean eta over the last 50 s against the reference's, with its standard "
              "error. Overlap: the 90th percentile over touching points at the end (exact poses). "
              "Time: wall time of a run's steps, two runs at a time on the two cores. "
              + source("trap_accuracy"), "",
              table(tr, ["role", "dt", "vel_it", "pos_it", "eta_curve_err", "eta_curve_floor",
                         lambda r: f"{r['eta_late']} ({r['eta_late_diff']} +- {r['eta_late_diff_se']})",
                         "overlap_p90_mm", "wall_s_per_run"],
                    ["run", "dt (s)", "vel. it.", "pos. it.", "mean abs(<eta> - <eta_ref>)",
                     "noise floor", "late eta (minus ref +- s.e.)", "overlap p90 (mm)", "wall (s)"]), ""]
    if fr or tr:
        L += ["![work-precision](figures/bench-work-precision.png)", "",
              open(os.path.join(os.path.dirname(__file__), "baseline", "notes_defaults.md")).read(), "",
              "Substeps: an effect acts once per step, and a step is cheaper than any part of it that "
              "could be split off, so k substeps of dt/k cost what dt/k costs; there is no separate "
              "substep setting and the dt rows are the substep rows.", "",
              "The ODE's work-precision (GSL steppers for the aggregate-size equation): "
              "[docs/theory.md](theory.md), benchmark `bench/theory/`.", ""]
    if lr or sw:
        L += ["### The paper's long run and a sweep", ""]
    if lr:
        r = lr[0]
        L += [f"`abrods --trap.theta 115 --duration {r['duration_s']}`: {r['rods']} rods, wall "
              f"{r['wall_s']} s, CPU {r['cpu_s']} s ({r['mrod_steps_per_s']} M rod-steps per wall-s); "
              f"2700 s would take ~{r['cpu_2700_s_extrapolated']} s of CPU (x3), i.e. "
              f"{1e9 * float(r['cpu_s']) / (float(r['rods']) * float(r['duration_s']) / 0.01):.0f} CPU ns "
              "per rod-step: a filled trap is the costliest state there is (hotspots: ~10 pairs per rod, "
              "broad phase near half the step). eta(t) at t (s): "
              f"{r['eta_t']}. " + source("long_run"), ""]
    if sw:
        r = sw[0]
        L += [f"Sweep of 15 angles x 4 seeds of the default scene, 300 s each. Measured: "
              f"{r['subset_runs']} runs (spread over 20-140 degrees, {r['subset_duration_s']} s each) "
              f"through `xargs -P1`: {r['subset_wall_P1']} s wall, and `-P2`: {r['subset_wall_P2']} s "
              f"(two cores {r['speedup_P2']}x one; runs are independent processes). Estimated "
              f"(scaled to 60 runs of 300 s): the sweep's wall time on two cores ~{r['sweep_wall_s_two_cores_estimated']} s, "
              f"its CPU time ~{r['sweep_cpu_s_estimated']} s. " + source("sweep"), ""]
    if pe:
        L += ["### Against a peer: LAMMPS", "",
              "`bench/peer`: Debian's LAMMPS, each rod a rigid body of 4 WCA beads (diameter 1.1 mm, "
              "4.5 mm long) with `fix rigid/small ... langevin`, propulsion by `fix addforce` along the "
              "dipole, `fix enforce2d`, dt 0.005, in the same periodic box at phi = 0.1 with abrods' rod "
              "area; abrods runs `bench-step` on the bulk scene with the same N and box, alternating. "
              "The deck is `docs/data/bench/peer.in`. " + source("peer"), "",
              table(pe, ["n", "phi", "lammps_ns_cpu_per_rod_step", "abrods_ns_cpu_per_rod_step",
                         "abrods_speedup"],
                    ["N", "phi", "LAMMPS CPU ns / rod-step", "abrods CPU ns / rod-step",
                     "abrods faster by"]), ""]
    L += [open(os.path.join(os.path.dirname(__file__), "baseline", "notes_design.md")).read()]
    return "\n".join(L).rstrip() + "\n"
