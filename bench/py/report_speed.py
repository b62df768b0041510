"""The section "Speed against c553049" of docs/performance.md, from the
speed_*.csv parts (bench/py/speed.py), the eta readings under
docs/data/bench/speed_eta/ (bench/py/speed_eta.py) and the reading in
bench/py/notes_speed.md. Every number printed here is read from a CSV."""
import os

from report_port import commands, loads, med
from report_util import load, table


def ratio(rows, theta, label):
    return med(rows, "rod_s_per_cpu_s", theta_deg=theta, build=label) / med(
        rows, "rod_s_per_cpu_s", theta_deg=theta, build="c553049")


def targets(tr, lr, bk):
    T = []
    for theta in ("90", "115"):
        if not tr or not any(r["theta_deg"] == theta and r["build"] == "c553049" for r in tr):
            continue
        f = [r for r in tr if r["theta_deg"] == theta and r["build"] == "new-fast"]
        x, code = ratio(tr, theta, "new-fast"), ratio(tr, theta, "new")
        p90 = max(float(r["p90_overlap_mm"]) for r in f)
        deep = max(float(r["max_overlap_mm"]) for r in f)
        T.append((f"filled trap {theta} deg: >= 2x c553049's rod-s per CPU-s at the accuracy target",
                  f"{x:.2f}x at dt 0.04 s, 24 substeps (p90 {p90:.3f} mm, deepest {deep:.3f} mm at the "
                  f"end); the code alone at the old flags {code:.2f}x",
                  ("2x reached" if x >= 2 else f"a further {2 / x:.2f}x needed") +
                  "; missed at the accuracy target: over a run the contacts leave it (below)"))
    for r in lr or []:
        if r["build"] == "new-fast":
            cpu = float(r["process_cpu_s"])
            T.append(("the paper's 2700 s run (115 deg) in <= 80 s CPU",
                      f"{cpu:.0f} s at dt 0.04 s, 24 substeps (p90 {float(r['p90_overlap_mm']):.3f} mm, "
                      f"deepest {float(r['max_overlap_mm']):.3f} mm at the end)",
                      ("met" if cpu <= 80 else f"missed ({cpu / 80:.2f}x over)") +
                      ", at a step whose contacts leave the target over a run"))
    for phi in ("0.1", "0.4"):
        for label in ("new", "c553049"):
            big = med(bk or [], "ns_cpu_per_rod_step", n="100000", phi=phi, build=label)
            small = med(bk or [], "ns_cpu_per_rod_step", n="1000", phi=phi, build=label)
            if big == big and small == small:
                q = big / small
                T.append((f"N = 1e5 within 1.3x the cost per rod-step of 1e3, phi {phi} ({label})",
                          f"{q:.2f}x ({big:.0f} against {small:.0f} ns)",
                          "met" if q <= 1.3 else f"missed ({q / 1.3:.2f}x over)"))
    for r in bk or []:
        if r["n"] == "1000000":
            T.append(("a 1e6-rod bulk run (phi 0.1), its memory and cost",
                      f"{float(r['ns_cpu_per_rod_step']):.0f} CPU ns per rod-step "
                      f"({float(r['ns_cpu_per_rod_step']) * 1e-3:.1f} CPU s per step), peak RSS "
                      f"{int(r['rss_peak_kb']) / 1048576:.2f} GiB ({r['bytes_per_rod']} B per rod)", "stated"))
    T.append(("bulk N = 1e3, 1e4 against LAMMPS at matched overlap (bench/peer)",
              "not measured: bench/peer still compares the cost per rod-step", "not done"))
    return T


def section(data):
    tr, lr, bk = (load(data, n) for n in ("speed_trap", "speed_longrun", "speed_bulk"))
    bk = (bk or []) + (load(data, "speed_bulk_1e5") or []) or None
    eta = {n: load(os.path.join(data, "speed_eta"), n) for n in ("trap90", "thetac130")}
    if not any((tr, lr, bk)):
        return []
    L = ["## Speed against c553049", "",
         "This build against c553049 (the build before this section's changes; bench/README.md), "
         "alternated back to back by `bench/run --only speed_trap,speed_longrun,speed_bulk` "
         "(bench/py/speed.py). *c553049* is that build at its defaults (dt 0.02 s, 24 substeps); "
         "*new* this build at the same flags (the same trajectory, bit for bit); *new-fast* this build "
         "at dt 0.04 s, 24 substeps, `--engine.dt-bound 1.5`. *new* is the build of commit eba2192 in "
         "speed_trap and speed_longrun and of 713a436 (the velocity writes in body order as well) in "
         "speed_bulk; both run c553049's trajectories bit for bit.", "",
         table(targets(tr, lr, bk), [0, 1, 2], ["target", "measured", "verdict"]), ""]
    notes = os.path.join(os.path.dirname(__file__), "notes_speed.md")
    if os.path.exists(notes):
        L += [open(notes).read().strip(), ""]
    if tr:
        L += ["### Filled trap, 90 and 115 deg", "",
              f"bench-step, warm-up 120 s, 20 s measured, one thread, two rounds (the second reversed); "
              f"overlaps at the end. {loads(tr)}.", "",
              table(tr, ["theta_deg", "build", "round", "dt", "substeps", "rods", "ns_cpu_per_rod_step",
                         "rod_s_per_cpu_s", "p90_overlap_mm", "max_overlap_mm", "load1_before"],
                    ["trap (deg)", "build", "round", "dt (s)", "substeps", "rods", "CPU ns / rod-step",
                     "rod-s / CPU-s", "overlap p90 (mm)", "overlap max (mm)", "load before"]), "",
              *commands(data, "speed_trap")]
    if lr:
        L += ["### The paper's run, `--trap.theta 115 --duration 2700`, whole", "",
              f"CPU time of the whole process (placement included); overlaps and eta from its summary. "
              f"{loads(lr)}.", "",
              table(lr, ["build", "dt", "substeps", "process_cpu_s", "p90_overlap_mm", "max_overlap_mm",
                         "eta", "load1_before"],
                    ["build", "dt (s)", "substeps", "CPU (s)", "overlap p90 (mm)", "overlap max (mm)",
                     "eta (mean over the last half)", "load before"]), "",
              *commands(data, "speed_longrun")]
    if bk:
        L += ["### Bulk scaling in N", "",
              "`bench/scenes/bulk.ini` (dt 0.01 s, 24 substeps), box side for the area fraction; N <= 1e4 two "
              "rounds alternating, 1e5 once per build (phi 0.1: rounds 2-3 from the part speed_bulk_1e5), "
              f"1e6 this build once. {loads(bk)}.", "",
              table(bk, ["n", "phi", "build", "round", "steps", "ns_cpu_per_rod_step", "rod_s_per_cpu_s",
                         "p90_overlap_mm", "max_overlap_mm", "bytes_per_rod", "rss_peak_kb", "load1_before"],
                    ["N", "phi", "build", "round", "steps", "CPU ns / rod-step", "rod-s / CPU-s",
                     "overlap p90 (mm)", "overlap max (mm)", "peak RSS / rod (B)", "peak RSS (kB)",
                     "load before"]), "",
              *commands(data, "speed_bulk"), *commands(data, "speed_bulk_1e5")]
    if eta["trap90"] or eta["thetac130"]:
        L += ["### eta and the contacts at dt 0.04 s against dt 0.02 s", "",
              "`bench/py/speed_eta.py` over abrods-sweep workdirs (one run per seed; the commands are in "
              "`docs/data/bench/speed_eta/*.commands`): eta averaged over each run's window, its mean and "
              "standard error over seeds, the runs filled at the end (eta >= 0.1), and the overlaps of the "
              "time series after 10 s: the worst sample's 90th percentile, the deepest contact, the mean "
              "share of samples deeper than 0.2 mm; z and the Mann-Whitney p compare a row with the first.", ""]
        heads = ["setting", "seeds", "eta (mean)", "SE", "filled at end", "worst p90 (mm)", "deepest (mm)",
                 "share deeper than 0.2 mm", "z", "Mann-Whitney p"]
        cols = ["setting", "seeds", "eta_mean", "eta_se", "filled_at_end", "p90_worst_mm", "deepest_mm",
                "deep_share", lambda r: r.get("z_vs_first") or "-", lambda r: r.get("mann_whitney_p_vs_first") or "-"]
        for name, title in (("trap90", "Default scene (90 deg, tau 20 s), 300 s, eta over t >= 150 s"),
                            ("thetac130", "The threshold: kick noise epsilon 0.7, 130 deg, 2700 s, eta over "
                                          "the last third")):
            if eta[name]:
                L += [f"{title} (`docs/data/bench/speed_eta/{name}.csv`):", "", table(eta[name], cols, heads), ""]
    return L
