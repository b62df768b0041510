"""Writes docs/performance.md from the result CSVs under docs/data/bench/.

Every table names the CSV it comes from and the file of exact commands that
made it (DATA/PART.commands); text that is not a measurement says so."""
import os
import platform
import subprocess

from report_util import load, table, spread_note
import report_baseline
import report_port
import turn_sweep

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def source(part):
    return f"Data: `docs/data/bench/{part}.csv`; exact commands: `docs/data/bench/{part}.commands`."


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
            f"g++ {gxx} -O3 (CMake Release); Box2D v3.1.1 built from source for v3, Debian Box2D {box2d} for "
            "the 2.4.1 baseline.\n"
            f"- **Load.** 1-minute load average at the start and end of each part: {loads}. " + shared +
            "Costs are CPU time of the process (getrusage; LAMMPS: loop time x its CPU share) unless a "
            "table says wall, and comparisons are ratios of runs alternated in one session.")


def write(data, out, quick=False):
    figdir = os.path.join(os.path.dirname(out), "figures")
    os.makedirs(figdir, exist_ok=True)
    L = ["# Performance", ""]
    if quick:
        L += ["(bench/run --quick: tiny sizes, numbers meaningless; this file only checks the report.)", ""]
    L += ["How fast abrods is on Box2D v3.1.1 (built from source, `cmake/box2d.cmake`), against the "
          "Box2D 2.4.1 build it was ported from (commit 06ec24f), and the port's targets. "
          "Written by `bench/run` from the CSVs in `docs/data/bench/` (re-run a part with "
          "`bench/run --force PART`; `bench/run --quick` is the ctest `bench.run_quick`). Every number "
          "below is read from a committed CSV, and the commands that made it are shown beside it.", "",
          "## Machine and method", "", machine(data),
          "- Builds: v3 = a git worktree of the commit named in each part's commands (`/tmp/v3`, "
          "`cmake -DCMAKE_BUILD_TYPE=Release -DABRODS_BUILD_TESTS=OFF`), 2.4.1 = a worktree of 06ec24f "
          "(`/tmp/baseline`, same flags, Debian's libbox2d-dev 2.4.1); see bench/README.md.",
          "- A *rod-step* is one rod advanced by one step of dt; cost per rod-step = CPU time of the "
          "measured steps / (rods x steps), after a warm-up, placement excluded. Speed = simulated "
          "rod-seconds per CPU-second = rods x steps x dt / CPU time, always given with the overlap "
          "it was reached at.", ""]
    sc, ef, fr, tr = (load(data, n) for n in ("scaling", "effects", "free_rod", "trap_accuracy"))
    lr, sw, pe, ke, hs = (load(data, n) for n in ("long_run", "sweep", "peer", "kernels", "hotspots"))
    sf = load(data, "sweep_full")
    T, P = report_port.sections(data, figdir, quick)
    for r in pe or []:
        sp = float(r["abrods_speedup"])
        T.append((f"(g) >= 1.2x faster than LAMMPS per rod-step, N = {r['n']}, phi {r['phi']}",
                  f"{sp:.2f}x (LAMMPS {r['lammps_ns_cpu_per_rod_step']} ns, abrods v3 "
                  f"{r['abrods_ns_cpu_per_rod_step']} ns)",
                  "met" if sp >= 1.2 else f"missed (a further {1.2 / sp:.1f}x needed)"))
    if T:
        L += ["## Targets of the port", "", table(T, [0, 1, 2], ["target", "measured", "verdict"]), ""]
        notes = os.path.join(os.path.dirname(__file__), "notes_port.md")
        if os.path.exists(notes) and not quick:
            L += [open(notes).read(), ""]
    L += P
    L += turn_sweep.section(data)
    if any((sc, ef, fr, tr, lr, sw, pe, ke, hs, sf)):
        L += ["## Further benchmarks on v3 (bench/run parts)", ""]

    if sc:
        scaling_fig = os.path.join(figdir, "perf_scaling.png")
        try:
            import plots
            plots.scaling(sc, scaling_fig)
        except ImportError:
            pass
        L += ["### Scaling in N", "",
              "Bulk scene `bench/scenes/bulk.ini` (periodic box, no trap, tau 20 s, dt 0.01 s, 16 "
              "substeps, one thread), random placement, box side for the area fraction phi. " + source("scaling"), "",
              table(sc, ["n", "phi", "ns_cpu_per_rod_step", "mrod_steps_per_cpu_s", "ns_per_rod_step",
                         "bytes_per_rod", "max_overlap_mm"],
                    ["N", "phi", "CPU ns / rod-step", "M rod-steps / CPU-s", "wall ns / rod-step",
                     "peak RSS / rod (B)", "deepest overlap (mm)"]), "",
              "![scaling](figures/perf_scaling.png)", ""]
    if hs:
        L += ["### Where the time goes", "",
              "perf profiles (self time, `perf report --no-children --sort sym`; Box2D v3.1 is linked "
              "statically, so its functions resolve by name). " + source("hotspots"), "",
              table(hs, ["scene", "ns_cpu_per_rod_step"], ["scene", "CPU ns / rod-step"]), ""]
        for r in hs:
            if r["profile"]:
                L += [f"- **{r['scene']}**: {r['profile']}"]
        L += [""]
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
        wp_fig = os.path.join(figdir, "perf_accuracy.png")
        try:
            import plots
            if fr and tr:
                plots.work_precision(fr, tr, wp_fig)
        except ImportError:
            pass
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
              "reference dt = 0.00125 s with 16 substeps. Trajectories are chaotic, so a setting is "
              "judged by its seed means: the mean over t of |<eta(t)> - <eta_ref(t)>| next to the noise "
              "floor that the seed-to-seed spread alone gives it (E|x| of the difference of two seed "
              "means), and the mean eta over the last 50 s against the reference's, with its standard "
              "error. Overlap: the 90th percentile over touching points at the end (exact poses). "
              "Time: wall time of a run's steps, two runs at a time on the two cores. "
              + source("trap_accuracy"), "",
              table(tr, ["role", "dt", "substeps", "hertz", "length_units", "eta_curve_err", "eta_curve_floor",
                         lambda r: f"{r['eta_late']} ({r['eta_late_diff']} +- {r['eta_late_diff_se']})",
                         "overlap_p90_mm", "wall_s_per_run"],
                    ["run", "dt (s)", "substeps", "contact Hz", "length units", "mean abs(<eta> - <eta_ref>)",
                     "noise floor", "late eta (minus ref +- s.e.)", "overlap p90 (mm)", "wall (s)"]), ""]
    if fr or tr:
        L += ["![accuracy](figures/perf_accuracy.png)", "",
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
              "area; abrods (v3, one thread) runs `bench-step` on the bulk scene with the same N and box, "
              "1 s warm-up then as many steps as LAMMPS runs (2e6 rod-steps), alternating; the rods of "
              "abrods' persistent bulk cluster within seconds (see the perf notes under (c)), LAMMPS' "
              "start from a lattice. The deck is `docs/data/bench/peer.in`. " + source("peer"), "",
              table(pe, ["n", "phi", "lammps_ns_cpu_per_rod_step", "abrods_ns_cpu_per_rod_step",
                         "abrods_speedup", "steps", lambda r: r.get("load1_before", "-")],
                    ["N", "phi", "LAMMPS CPU ns / rod-step", "abrods CPU ns / rod-step",
                     "abrods faster by", "steps", "load before"]), "",
              "```", *open(os.path.join(data, "peer.commands")).read().strip().split(chr(10)), "```", ""]
    base = os.path.join(ROOT, "docs", "data", "bench", "baseline-06ec24f")
    if os.path.isdir(base):
        L += ["## Baseline: Box2D 2.4.1, measured at commit 06ec24f", "",
              "Everything in this section was measured on the Box2D 2.4.1 build before the port (Debian's "
              "libbox2d 2.4.1, 8 velocity / 3 position iterations, the optional contact projection) and "
              "is kept as the baseline; it says nothing about the v3 build. Its CSVs and commands are "
              "under `docs/data/bench/baseline-06ec24f/`, its figures are `docs/figures/bench-*.png`. " +
              ("The LAMMPS peer comparison (target 5) was re-measured on v3 above."
               if pe else "The LAMMPS peer comparison (target 5) was not re-measured on v3: its numbers "
               "below are 2.4.1's."), "", report_baseline.sections(base)]
    with open(out, "w") as f:
        f.write("\n".join(L).rstrip() + "\n")
