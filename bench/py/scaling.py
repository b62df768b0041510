"""Scaling in N at two densities: rod-steps/s, ns per rod-step, bytes per rod.

Each (N, phi) runs in its own process (so its peak RSS is its own), rounds
alternate the order, and the median of the rounds is kept."""
from common import median, run, csv_rows, say, side_for


def measure(ctx):
    ns = [100, 300] if ctx.quick else [100, 1000, 10000, 100000]
    phis = [0.1, 0.4]
    rounds = 1 if ctx.quick else 2
    results = {}
    for r in range(rounds):
        cases = [(n, p) for n in ns for p in phis]
        if r % 2:
            cases.reverse()
        for n, phi in cases:
            if r > 0 and n >= 100000:
                continue  # one round: placing 1e5 rods at phi = 0.4 alone takes minutes
            # About 2e6 rod-steps per point (0.2e6 quick), at least 20 steps.
            measure_s = max(0.2, min(4.0, (2e5 if ctx.quick else 2e6) / n * 0.01))
            cmd = [ctx.bin("bench-step"), "-c", ctx.scene("bulk.ini"), "--threads", "1", "--count", str(n),
                   "--box.side", f"{side_for(n, phi):.4f}", "--bench.header", "1",
                   "--bench.warmup", "0.2" if ctx.quick else "1", "--bench.measure", f"{measure_s:g}"]
            row = csv_rows(run(cmd, ctx.log if r == 0 else None))[0]
            say(f"scaling N={n} phi={phi}: {row['mrod_steps_per_s']} M rod-steps/s")
            results.setdefault((n, phi), []).append(row)
    out = []
    for (n, phi), rows in sorted(results.items()):
        ns_per = median([float(x["ns_per_rod_step"]) for x in rows])
        cpu_per = median([float(x["ns_cpu_per_rod_step"]) for x in rows])
        out.append({"n": n, "phi": phi, "ns_per_rod_step": f"{ns_per:.1f}",
                    "mrod_steps_per_s": f"{1e3 / ns_per:.3f}", "ns_cpu_per_rod_step": f"{cpu_per:.1f}",
                    "mrod_steps_per_cpu_s": f"{1e3 / cpu_per:.3f}",
                    "bytes_per_rod": median([float(x["bytes_per_rod"]) for x in rows]),
                    "rss_peak_kb": max(int(x["rss_peak_kb"]) for x in rows),
                    "max_overlap_mm": rows[0]["max_overlap_mm"], "rounds": len(rows)})
    return out
