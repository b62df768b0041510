"""Helpers every part of the report shares: reading a part's CSV, Markdown
tables, the machine and load lines, the long run and sweep paragraphs, and
the notes on the effect table."""
import os
import platform
import subprocess

from common import read_csv


def load(data, name):
    path = os.path.join(data, name + ".csv")
    return read_csv(path) if os.path.exists(path) else None


def table(rows, cols, heads):
    out = ["| " + " | ".join(heads) + " |", "|" + "---|" * len(heads)]
    for r in rows:
        out.append("| " + " | ".join(str(c(r) if callable(c) else r[c]) for c in cols) + " |")
    return "\n".join(out)


def kernels_section(ke, source):
    """The cost of the abrods layer: Sim::step against a bare Box2D loop (bench-kernels). `source(part)` names a part's CSV and commands."""
    if not ke:
        return []
    return ["### Cost of the abrods layer: Sim::step against a bare Box2D loop", "",
          "`bench-kernels` (Google Benchmark): the same world, stepped by `Sim::step` or by a bare "
          "loop that only resets each rod's velocity along its axis and calls `b2World::Step`. "
          "Walled box, `--tau inf`: propulsion is the only effect, so the difference is all that "
          "the effect machinery and the absent effects cost. " + source("kernels"), "",
          table(ke, ["name", "cpu_time_us", "rod_steps_per_s"], ["benchmark", "CPU us per step",
                                                                  "rod-steps/s"]), ""]


def effects_section(ef, source):
    """What each effect costs, with the note on what the table resolves. `source(part)` names a part's CSV and commands."""
    if not ef:
        return []
    return ["### What each effect costs", "",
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


def free_rod_section(fr, source):
    """The free rod against the exact active-Brownian results. `source(part)` names a part's CSV and commands."""
    if not fr:
        return []
    return ["#### Free rod against the exact active-Brownian results",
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


def spread_note(ef):
    """What the effect table resolves, from its own min/max columns: a cost is
    resolved when every round falls on the same side of the base."""
    base = [r for r in ef if r["variant"] != "base"]
    big = [f"{r['variant']} {float(r['time_vs_base']):.2f}x" for r in base
           if float(r["min"]) > 1 or float(r["max"]) < 1]
    small = [r["variant"] for r in base if not (float(r["min"]) > 1 or float(r["max"]) < 1)]
    return ("Resolved (every round on the same side of the base): " + "; ".join(big) +
            ". Within the rounds' spread, so not told apart from the base: " + "; ".join(small) + ".")


def absent_note(ef):
    r = pick(ef, variant="translational diffusion D=0")
    return (f"--diffusion 0 {100 * (float(r['time_vs_base']) - 1):+.1f} % "
            f"(rounds {100 * (float(r['min']) - 1):+.0f} to {100 * (float(r['max']) - 1):+.0f} %)") if r else "-"


def pick(rows, **kw):
    for r in rows:
        if all(str(r[k]) == str(v) for k, v in kw.items()):
            return r
    return None


def software():
    """This machine's kernel, g++ and Debian Box2D, as bench/run records them with each part it
    measures (machine.csv), so that a report written later, or elsewhere, names the measuring ones."""
    box2d = subprocess.run(["dpkg-query", "-W", "-f", "${Version}", "libbox2d-dev"],
                           capture_output=True, text=True).stdout or "?"
    gxx = subprocess.run(["g++", "-dumpfullversion"], capture_output=True, text=True).stdout.strip() or "?"
    return {"kernel": f"{platform.system()} {platform.release()}", "gxx": gxx, "box2d_debian": box2d}


def machine(data, engines):
    """The machine and load lines of a report section, from the data's machine.csv: the CPU, the
    cores, each part's load average and, where the parts recorded them, the kernel, g++ and
    Debian's Box2D ("{box2d}" in `engines`, what follows the compiler); parts measured before
    those were recorded get this machine's, said so."""
    rows = load(data, "machine") or []
    cpu = rows[0]["cpu"] if rows else "?"
    cores = " / ".join(sorted({r["cores"] for r in rows if r.get("cores")})) or str(os.cpu_count())
    now = software()
    had = rows and all(r.get(k) for r in rows for k in now)
    sw = {k: " / ".join(sorted({r[k] for r in rows})) if had else v for k, v in now.items()}
    unrecorded = ("" if had else " The kernel, g++ and Debian Box2D were not recorded with these parts; "
                  "those shown are the machine's that wrote this report.")
    loads = ", ".join(f"{r['part']} {r['loadavg_start']}->{r['loadavg_end']}" for r in rows)
    # trap_accuracy and sweep run two processes themselves; the rest one.
    own = {"trap_accuracy": 2, "sweep": 2}
    busy = [r["part"] for r in rows
            if max(float(r["loadavg_start"]), float(r["loadavg_end"])) > own.get(r["part"], 1) + 0.5]
    shared = (f"Parts measured while another job ran beside them (load more than 0.5 above the "
              f"part's own processes): {', '.join(busy)}; their figures carry that job's cache and "
              "memory-bandwidth contention (and, above 2, a share of a core). " if busy else
              "No part ran with other jobs on the cores beyond the benchmark's own. ")
    return (f"- Machine: {cpu}, {cores} cores (a VM), {sw['kernel']}; g++ {sw['gxx']} -O3 (CMake Release)"
            f"{engines.format(box2d=sw['box2d_debian'])}{unrecorded}\n"
            f"- **Load.** 1-minute load average at the start and end of each part: {loads}. " + shared +
            "Costs are CPU time of the process (getrusage; LAMMPS: loop time x its CPU share) unless a "
            "table says wall, and comparisons are ratios of runs alternated back to back.")


# Why the accuracy tables have no substep rows, and where the ODE's work-precision is.
SUBSTEPS_NOTE = ["Substeps: an effect acts once per step, and a step is cheaper than any part of it that "
                 "could be split off, so k substeps of dt/k cost what dt/k costs; there is no separate "
                 "substep setting and the dt rows are the substep rows.", "",
                 "The ODE's work-precision (GSL steppers for the aggregate-size equation): "
                 "[docs/theory.md](theory.md), benchmark `bench/theory/`.", ""]


def long_run_and_sweep(lr, sw, source):
    """The paper's long run and the sweep estimate, from their parts' rows; `source(part)` names
    a part's CSV and commands."""
    L = ["### The paper's long run and a sweep", ""] if lr or sw else []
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
    return L
