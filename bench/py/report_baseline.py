"""The baseline section of docs/performance.md: Box2D 2.4.1, measured at
commit 06ec24f (the last pre-port commit), from the CSVs that moved to
docs/data/bench/baseline-06ec24f/. This is 06ec24f's bench/py/report.py with
its headings one level down, its notes from bench/py/baseline/ and no
plotting (its figures, docs/figures/bench-*.png, are the 2.4.1 ones)."""
import os

import report_util
from report_util import load, table, absent_note, pick

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def source(part):
    return (f"Data: `docs/data/bench/baseline-06ec24f/{part}.csv`; exact commands: "
            f"`docs/data/bench/baseline-06ec24f/{part}.commands`.")


def machine(data):
    return report_util.machine(data, ", Debian Box2D {box2d}.")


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
    L += report_util.kernels_section(ke, source)
    L += report_util.effects_section(ef, source)
    if fr or tr:
        L += ["### What accuracy costs in time", ""]
    L += report_util.free_rod_section(fr, source)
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
              *report_util.SUBSTEPS_NOTE]
    L += report_util.long_run_and_sweep(lr, sw, source)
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
