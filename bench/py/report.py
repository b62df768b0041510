"""Writes docs/performance.md from the result CSVs under docs/data/bench/.

Every table names the CSV it comes from and the file of exact commands that
made it (DATA/PART.commands); text that is not a measurement says so."""
import os

import report_util
from report_util import load, table
import report_baseline
import report_port
import report_speed
import turn_sweep

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def source(part):
    return f"Data: `docs/data/bench/{part}.csv`; exact commands: `docs/data/bench/{part}.commands`."


def machine(data):
    return report_util.machine(data, "; Box2D v3.1.1 built from source for v3, Debian Box2D {box2d} for the 2.4.1 baseline.")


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
    L += report_speed.section(data)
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
    L += report_util.kernels_section(ke, source)
    L += report_util.effects_section(ef, source)
    if fr or tr:
        wp_fig = os.path.join(figdir, "perf_accuracy.png")
        try:
            import plots
            if fr and tr:
                plots.work_precision(fr, tr, wp_fig)
        except ImportError:
            pass
        L += ["### What accuracy costs in time", ""]
    L += report_util.free_rod_section(fr, source)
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
              *report_util.SUBSTEPS_NOTE]
    L += report_util.long_run_and_sweep(lr, sw, source)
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
