"""The port sections of docs/performance.md: Box2D v3.1.1 against the 2.4.1
baseline and the issue's targets, from the port_*.csv parts (bench/py/port.py).
Every number printed here is read from a CSV; the commands are shown next to
each table (all of them, deduplicated, from PART.commands)."""
import os

from common import median
from report_util import load, table


def commands(data, part):
    path = os.path.join(data, part + ".commands")
    if not os.path.exists(path):
        return []
    seen, lines = set(), []
    for line in open(path).read().splitlines():
        if line and line not in seen:
            seen.add(line)
            lines.append(line)
    return [f"Data: `docs/data/bench/{part}.csv`; commands (`docs/data/bench/{part}.commands`, "
            "deduplicated; rounds repeat them in alternating order):", "", "```", *lines, "```", ""]


def loads(rows):
    xs = [float(r["load1_before"]) for r in rows]
    return f"1-minute load before the runs {min(xs):.2f}-{max(xs):.2f}"


def med(rows, col, **kw):
    sel = [float(r[col]) for r in rows if all(str(r[k]) == str(v) for k, v in kw.items()) and r[col] != ""]
    return median(sel) if sel else float("nan")


def verdict(ok, miss):
    return "met" if ok else f"missed ({miss})"


def sections(data, figdir, quick=False):
    """Returns (targets table rows, markdown lines of the port sections)."""
    tr, lr, bk, th, wl, wp = (load(data, n) for n in ("port_trap", "port_longrun", "port_bulk",
                                                       "port_threads", "port_walls", "port_wp"))
    big = load(data, "port_bulk_big")
    if bk and big:
        bk = bk + big
    T, L = [], []
    if tr:
        L += ["## (a) Filled trap, the costliest state: v3 against 2.4.1", "",
              "Default scene (`models/periodic-19.3l.ini`, 90 deg trap) and `--trap.theta 115`, "
              "`bench-step` warm-up 120 s (the trap fills), 20 s measured, each engine at its defaults: v3 "
              "dt 0.02 s, 24 substeps, contact hertz auto, length units 10, one thread; 2.4.1 dt 0.01 s, "
              "8 velocity / 3 position iterations. So the cost per rod-step is not the comparison; "
              "rod-seconds per CPU-second is. Two rounds, old and new alternating; the median of "
              "the rounds. Overlaps are over touching points at the end of the run (exact poses): v3's "
              "from bench-step, 2.4.1's from its `abrods --duration 140` summary (its bench-step has no "
              "p90; same seed and steps, so the same final poses). " + loads(tr) + ".", ""]
        rows = []
        for theta in ("90", "115"):
            for eng in ("2.4.1", "v3"):
                sel = [r for r in tr if r["theta_deg"] == theta and r["engine"] == eng]
                if not sel:
                    continue
                rows.append({"theta": theta, "engine": eng, "rods": sel[0]["rods"],
                             "ns": f"{med(sel, 'ns_cpu_per_rod_step'):.0f}",
                             "rs": f"{med(sel, 'rod_s_per_cpu_s'):.2f}",
                             "p90": sel[0]["p90_overlap_mm"],
                             "max": sel[0]["max_overlap_mm_summary"] or sel[0]["max_overlap_mm"],
                             "rounds": ", ".join(f"{float(r['ns_cpu_per_rod_step']):.0f}" for r in sel),
                             "load": ", ".join(r["load1_before"] for r in sel)})
        L += [table(rows, ["theta", "engine", "rods", "ns", "rs", "p90", "max", "rounds", "load"],
                    ["trap (deg)", "engine", "rods", "CPU ns / rod-step (median)", "rod-s / CPU-s",
                     "overlap p90 (mm)", "overlap max (mm)", "rounds (ns)", "load before"]), ""]
        for theta in ("90", "115"):
            po, pn = med(tr, "p90_overlap_mm", theta_deg=theta, engine="2.4.1"), \
                med(tr, "p90_overlap_mm", theta_deg=theta, engine="v3")
            ro, rn = med(tr, "rod_s_per_cpu_s", theta_deg=theta, engine="2.4.1"), \
                med(tr, "rod_s_per_cpu_s", theta_deg=theta, engine="v3")
            if po == po and pn == pn and ro == ro and rn == rn:
                L += [f"- {theta} deg: at the defaults v3's 90th-percentile overlap is {po / pn:.0f}x smaller "
                      f"than 2.4.1's ({po:.3f} -> {pn:.3f} mm) and it simulates {rn / ro:.1f}x the rod-seconds "
                      "per CPU-second; what that accuracy can be traded for is in (f)."]
        L += [""]
        for theta in ("90", "115"):
            o, n = med(tr, "rod_s_per_cpu_s", theta_deg=theta, engine="2.4.1"), \
                med(tr, "rod_s_per_cpu_s", theta_deg=theta, engine="v3")
            po, pn = med(tr, "p90_overlap_mm", theta_deg=theta, engine="2.4.1"), \
                med(tr, "p90_overlap_mm", theta_deg=theta, engine="v3")
            if o == o and n == n:
                T.append((f"(a) filled trap {theta} deg: rod-s per CPU-s >= 8x 2.4.1, each at its defaults",
                          f"{n / o:.2f}x ({o:.0f} -> {n:.0f}; overlap p90 {po:.3f} -> {pn:.3f} mm)",
                          verdict(n / o >= 8, f"a further {8 / (n / o):.1f}x needed")))
        # The per-rod-step target is at dt 0.01 s: the cheapest dt-0.01 point of
        # the work-precision grid (f, the same filled 90 deg trap) that meets the
        # accuracy target (p90 <= 0.05 mm, deepest <= 0.2 mm).
        o = med(tr, "ns_cpu_per_rod_step", theta_deg="90", engine="2.4.1")
        ok = [r for r in (wp or []) if r["engine"] == "v3" and r["dt"] == "0.01" and
              float(r["p90_overlap_mm"]) <= 0.05 and float(r["max_overlap_mm"]) <= 0.2]
        if o == o and ok:
            b = min(ok, key=lambda r: float(r["ns_cpu_per_rod_step"]))
            n = float(b["ns_cpu_per_rod_step"])
            T.append(("(a) filled trap 90 deg, dt 0.01 s: cost per rod-step >= 4x lower than 2.4.1 "
                      "(v3: cheapest grid point (f) within the overlap target)",
                      f"{o / n:.2f}x lower ({o:.0f} -> {n:.0f} CPU ns; {b['substeps']} substeps, hertz "
                      f"{b['hertz']}, length units {b['length_units']}, p90 {b['p90_overlap_mm']} mm)",
                      verdict(o / n >= 4, f"a further {4 / (o / n):.1f}x needed")))
        L += commands(data, "port_trap")
    if lr:
        L += ["## (b) The paper's long run, `--trap.theta 115 --duration 2700`", "",
              "**Extrapolated, not run whole.** `bench-step --trap.theta 115` with a 300 s warm-up and "
              "300 s measured (the trap is filled by 300 s, so the measured segment is the costly state), "
              "on one thread and on two. 2700 s is estimated as the whole process (placement + 0-600 s) "
              "plus 7 x the measured 300-600 s segment; CPU is the process's user + system time, wall "
              "the process's wall clock. " + loads(lr) + " (another job ran on the second core, so the two "
              "threads shared about one core and their wall time is pessimistic).", "",
              table(lr, ["threads", "rods", "simulated_s", "process_cpu_s", "process_wall_s", "segment_cpu_s",
                         "segment_wall_s", "segment_ns_cpu_per_rod_step", "segment_rod_s_per_cpu_s",
                         "p90_overlap_mm", "max_overlap_mm", "cpu_2700_s_extrapolated",
                         "wall_2700_s_extrapolated", "load1_before"],
                    ["threads", "rods", "simulated (s)", "CPU 0-600 s", "wall 0-600 s", "CPU 300-600 s",
                     "wall 300-600 s", "CPU ns / rod-step (segment)", "rod-s / CPU-s (segment)",
                     "overlap p90 (mm)", "overlap max (mm)", "CPU 2700 s (extrap.)", "wall 2700 s (extrap.)",
                     "load before"]), ""]
        one = next((r for r in lr if r["threads"] == "1"), None)
        two = next((r for r in lr if r["threads"] == "2"), None)
        if one:
            c = float(one["cpu_2700_s_extrapolated"])
            T.append(("(b) 2700 s at 115 deg: <= 120 s CPU on one core", f"~{c:.0f} s (extrapolated)",
                      verdict(c <= 120, f"{c / 120:.1f}x over")))
        if two:
            w = float(two["wall_2700_s_extrapolated"])
            par = float(two["segment_cpu_s"]) / float(two["segment_wall_s"])
            v = verdict(w <= 60, f"{w / 60:.1f}x over")
            if par < 1.3:
                v += (f"; but not a clean measurement of two threads: CPU / wall = {par:.2f}, the threads got about one "
                      "core between them (no free core at the time; with two free cores, two threads were slower "
                      "than one in (d))")
            if one:
                v += (f". Even a perfect 2x on the one-thread CPU figure would be "
                      f"~{float(one['cpu_2700_s_extrapolated']) / 2:.0f} s")
            T.append(("(b) 2700 s at 115 deg: <= 60 s wall with --threads 2", f"~{w:.0f} s (extrapolated)", v))
        L += commands(data, "port_longrun")
    if bk:
        L += ["## (c) Bulk scaling in N", "",
              "`bench/scenes/bulk.ini` (periodic, no trap, tau 20 s, dt 0.01 s), box side "
              "sqrt(N a / phi) (a = 0.032625 cm^2, `bench/py/common.py` side_for), warm-up 1 s, then "
              "~2e6 rod-steps (N = 1e3), 5e5 (1e4) or 10 steps (1e5) measured; v3 one thread at its "
              "defaults, 2.4.1 at its defaults for N <= 1e4; two rounds alternating (1e5 once; 1e5 at phi 0.4 "
              "in the separate part port_bulk_big), median. "
              + loads(bk) + ".", ""]
        rows = []
        for n in sorted({int(r["n"]) for r in bk}):
            for phi in ("0.1", "0.4"):
                for eng in ("2.4.1", "v3"):
                    sel = [r for r in bk if int(r["n"]) == n and r["phi"] == phi and r["engine"] == eng]
                    if sel:
                        rows.append({"n": n, "phi": phi, "engine": eng,
                                     "ns": f"{med(sel, 'ns_cpu_per_rod_step'):.0f}",
                                     "rs": f"{med(sel, 'rod_s_per_cpu_s'):.1f}",
                                     "p90": sel[0]["p90_overlap_mm"] or "-", "max": sel[0]["max_overlap_mm"],
                                     "b": sel[0]["bytes_per_rod"], "rounds": len(sel),
                                     "load": ", ".join(r["load1_before"] for r in sel)})
        L += [table(rows, ["n", "phi", "engine", "ns", "rs", "p90", "max", "b", "rounds", "load"],
                    ["N", "phi", "engine", "CPU ns / rod-step", "rod-s / CPU-s", "overlap p90 (mm)",
                     "overlap max (mm)", "peak RSS / rod (B)", "rounds", "load before"]), ""]
        rat = []
        for n in sorted({int(r["n"]) for r in bk}):
            for phi in ("0.1", "0.4"):
                o = med(bk, "ns_cpu_per_rod_step", n=n, phi=phi, engine="2.4.1")
                v = med(bk, "ns_cpu_per_rod_step", n=n, phi=phi, engine="v3")
                if o == o and v == v:
                    rat.append(f"N = {n}, phi {phi}: {v / o:.2f}x")
        if rat:
            L += ["- v3 cost per rod-step / 2.4.1's (medians, runs alternated back to back): " + "; ".join(rat) +
                  ". In the dilute bulk v3 is the costlier engine per step; cost per unit of accuracy was "
                  "compared only in the trap ((a), (f)), where v3's overlaps are far smaller (2.4.1's "
                  "bench-step has no p90 column).", ""]
        for phi in ("0.1", "0.4"):
            ns = sorted({int(r["n"]) for r in bk if r["phi"] == phi and r["engine"] == "v3"})
            if len(ns) >= 2:
                lo = med(bk, "ns_cpu_per_rod_step", phi=phi, engine="v3", n=ns[0])
                hi = med(bk, "ns_cpu_per_rod_step", phi=phi, engine="v3", n=ns[-1])
                v = verdict(hi / lo <= 1.5, f"{hi / lo / 1.5:.2f}x over")
                if ns[-1] < 100000:
                    v += f" up to N = {ns[-1]:g} (10^5 not run at this density: time)"
                T.append((f"(c) cost at N = {ns[-1]:g} within 1.5x of N = {ns[0]:g}, phi {phi}",
                          f"{hi / lo:.2f}x", v))
        L += commands(data, "port_bulk") + (commands(data, "port_bulk_big") if big else [])
    if th:
        L += ["## (d) Threads: 1 against 2", "",
              "`bench/scenes/bulk.ini`, N = 1e4, phi 0.4, warm-up 1 s, 1 s (100 steps) measured, wall time of "
              "the measured steps; three rounds alternating, speed-up = median over rounds of "
              "wall(1) / wall(2) within the round. " + loads(th) + ". A two-thread run needs a second free "
              "core: `bench/py/cores_free.py` (two "
              "CPU-burning processes for 3 s) measured how many cores our jobs got, just before the runs "
              "(`docs/data/bench/port_cores_free.csv`): "
              + ", ".join(f"{r['utc']} UTC {r['cores_got']} cores (load {r['load1_before']})"
                          for r in (load(data, "port_cores_free") or [])) + ".", "",
              table(th, ["round", "threads", "wall_s", "cpu_s", "ns_wall_per_rod_step", "ns_cpu_per_rod_step",
                         "p90_overlap_mm", "load1_before"],
                    ["round", "threads", "wall (s)", "CPU (s)", "wall ns / rod-step", "CPU ns / rod-step",
                     "overlap p90 (mm)", "load before"]), ""]
        ratios = []
        for r in sorted({x["round"] for x in th}):
            w = {x["threads"]: float(x["wall_s"]) for x in th if x["round"] == r}
            if "1" in w and "2" in w:
                ratios.append(w["1"] / w["2"])
        if ratios:
            s = median(ratios)
            par = median([float(x["cpu_s"]) / float(x["wall_s"]) for x in th if x["threads"] == "2"])
            v = verdict(s >= 1.7, f"{1.7 - s:.2f} short")
            if s < 1:
                v = (f"missed: two threads are slower than one, with two free cores (the two-thread runs "
                     f"used {par:.2f} cores)")
            if par < 1.3:
                v = (f"not measured: the two-thread runs' CPU / wall is {par:.2f}, so their threads never ran "
                     "at once (no free core on the shared machine); the measured ratio says nothing about "
                     "the engine")
            T.append(("(d) --threads 2 >= 1.7x faster (wall) than 1, N = 1e4, phi 0.4",
                      f"{s:.2f}x (rounds {', '.join(f'{x:.2f}' for x in ratios)})", v))
        L += commands(data, "port_threads")
    if wl:
        L += ["## (e) Periodic against walled box, same density", "",
              "`bench/scenes/bulk.ini --count 1000 --box.side 9.6`, 30 s (bench-step: 10 s warm-up, 20 s "
              "measured), `--box.type periodic` vs `square`, one thread, three rounds alternating; overlap "
              "at the end. **The walled box changes the physics**: persistent rods (tau 20 s) collect at "
              "the walls, where they jam, so the walled run is a different, denser-at-the-rim state, not "
              "the periodic one minus the ghosts. " + loads(wl) + ".", "",
              table(wl, ["round", "box", "ns_cpu_per_rod_step", "rod_s_per_cpu_s", "p90_overlap_mm",
                         "max_overlap_mm", "load1_before"],
                    ["round", "box", "CPU ns / rod-step", "rod-s / CPU-s", "overlap p90 (mm)",
                     "overlap max (mm)", "load before"]), ""]
        cr, pr = [], []
        for r in sorted({x["round"] for x in wl}):
            d = {x["box"]: x for x in wl if x["round"] == r}
            if "periodic" in d and "square" in d:
                cr.append(float(d["periodic"]["ns_cpu_per_rod_step"]) / float(d["square"]["ns_cpu_per_rod_step"]))
                sq = float(d["square"]["p90_overlap_mm"])
                pr.append(float(d["periodic"]["p90_overlap_mm"]) / sq if sq > 0 else float("inf"))
        if cr:
            c, p = median(cr), median(pr)
            T.append(("(e) periodic / walled CPU cost <= 1.15x", f"{c:.2f}x (rounds {', '.join(f'{x:.2f}' for x in cr)})",
                      verdict(c <= 1.15, f"{c / 1.15:.2f}x over")))
            T.append(("(e) periodic / walled overlap p90 <= 1.2x", f"{p:.2f}x (rounds {', '.join(f'{x:.2f}' for x in pr)})",
                      verdict(p <= 1.2, f"{p / 1.2:.2f}x over")))
        L += commands(data, "port_walls")
    if wp:
        fig = os.path.join(figdir, "perf_work_precision.png")
        try:
            import plots
            plots.port_work_precision(wp, fig)
        except ImportError:
            pass
        L += ["## (f) Work-precision on the filled default trap", "",
              "Default scene (90 deg, 372 rods), `bench-step` warm-up 120 s, 20 s measured, one thread, "
              "one run per setting: CPU per simulated second and the overlap at the end (90th percentile "
              "and deepest over touching points). eta: mean +- std over t >= 150 s of one 300 s "
              "`abrods` run (one seed) for a few settings. dt 0.04 s is left out: abrods refuses dt above "
              "0.0294 s at v = 0.34 cm/s and length units 10 (two rods may close by at most Box2D's "
              "speculative distance per step; at length units 1, dt <= 0.0029 s, hence those rows' "
              "0.0025 s), and running it at `--v 0.17` would be a different scene (half the speed, a "
              "different fill time), not a point on this curve. The default is dt 0.02 s, 24 substeps. "
              + loads(wp) + ".", "",
              table(wp, ["engine", "dt", "substeps", "hertz", "length_units", "cpu_per_sim_s",
                         "ns_cpu_per_rod_step", "rod_s_per_cpu_s", "p90_overlap_mm", "max_overlap_mm",
                         lambda r: r["eta_300s"] or "-", "load1_before"],
                    ["engine", "dt (s)", "substeps", "contact hertz", "length units", "CPU s / simulated s",
                     "CPU ns / rod-step", "rod-s / CPU-s", "overlap p90 (mm)", "overlap max (mm)",
                     "eta (300 s run)", "load before"]), "",
              "![work-precision](figures/perf_work_precision.png)", ""]
        for dt in ("0.01", "0.02"):
            pts = [(float(r["substeps"]), float(r["ns_cpu_per_rod_step"])) for r in wp
                   if r["engine"] == "v3" and r["dt"] == dt and r["hertz"] == "auto" and r["length_units"] == "10"]
            if len(pts) >= 3:
                n = len(pts)
                mx, my = sum(p[0] for p in pts) / n, sum(p[1] for p in pts) / n
                b = sum((x - mx) * (y - my) for x, y in pts) / sum((x - mx) ** 2 for x, _ in pts)
                a = my - b * mx
                L += [f"- Least-squares line through the dt {dt} s, hertz auto, length units 10 rows: "
                      f"cost = {a:.0f} ns + {b:.0f} ns x substeps per rod-step, so at 24 substeps "
                      f"{100 * a / (a + 24 * b):.0f} % of a step does not scale with the substeps."]
        same = [float(r["ns_cpu_per_rod_step"]) for r in wp if r["engine"] == "v3" and r["dt"] == "0.02" and
                r["substeps"] == "24" and r["hertz"] == "auto" and r["length_units"] == "10"]
        same += [float(r["ns_cpu_per_rod_step"]) for r in (tr or []) if r["engine"] == "v3" and r["theta_deg"] == "90"]
        if len(same) >= 2:
            L += [f"- Noise: each grid point is one run on the loaded machine. The default setting, measured "
                  f"{len(same)} times (this grid and the rounds of (a)), spans {min(same):.0f}-{max(same):.0f} "
                  f"CPU ns per rod-step ({100 * (max(same) / min(same) - 1):.0f} %), so cost differences "
                  "smaller than that (e.g. between the length-unit rows) are not resolved. The overlaps are "
                  "deterministic for a setting (same seed, same steps) and are resolved."]
        L += [""]
        old = [r for r in wp if r["engine"] == "2.4.1" and r["dt"] == "0.01"]
        if old:
            o = old[0]
            ok = [r for r in wp if r["engine"] == "v3" and float(r["p90_overlap_mm"]) <= float(o["p90_overlap_mm"])]
            if ok:
                best = max(ok, key=lambda r: float(r["rod_s_per_cpu_s"]))
                ratio = float(best["rod_s_per_cpu_s"]) / float(o["rod_s_per_cpu_s"])
                T.append(("(a)/(f) rod-s per CPU-s >= 8x 2.4.1 at no worse overlap p90 (filled 90 deg trap, "
                          "best v3 setting of the grid)",
                          f"{ratio:.2f}x: dt {best['dt']}, {best['substeps']} substeps, hertz {best['hertz']}, "
                          f"length units {best['length_units']} ({best['rod_s_per_cpu_s']} rod-s/CPU-s, p90 "
                          f"{best['p90_overlap_mm']} mm) vs 2.4.1 dt 0.01 ({o['rod_s_per_cpu_s']}, p90 "
                          f"{o['p90_overlap_mm']} mm)", verdict(ratio >= 8, f"a further {8 / ratio:.1f}x needed")))
        L += commands(data, "port_wp")
    return T, L
