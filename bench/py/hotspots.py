"""Where the time goes: perf profiles of three scenes (Box2D v3.1 is linked
statically, so its functions resolve by symbol)."""
import bisect
import re
import shutil
import subprocess

from common import csv_rows, run, say, side_for

SCENES = [
    ("bulk N=1000 phi=0.1", ["-c", "@bulk", "--count", "1000", "--box.side", f"{side_for(1000, 0.1):.4f}"]),
    ("bulk N=10000 phi=0.4", ["-c", "@bulk", "--count", "10000", "--box.side", f"{side_for(10000, 0.4):.4f}"]),
    ("trap 115 deg, filled", ["--trap.theta", "115"]),
]


def symbols(lib):
    out = subprocess.run(["nm", "-DC", "--defined-only", lib], capture_output=True, text=True).stdout
    syms = []
    for line in out.splitlines():
        p = line.split(None, 2)
        if len(p) == 3:
            syms.append((int(p[0], 16), p[2].strip()))
    syms.sort()
    return syms


def top(report_text, syms, k=12):
    keys = [s[0] for s in syms]
    agg = {}
    for line in report_text.splitlines():
        m = re.match(r"\s+([\d.]+)%\s+\[\.\]\s+(.*)$", line)
        if not m:
            continue
        name = m.group(2).strip()
        if name.startswith("0x") and syms:
            i = bisect.bisect_right(keys, int(name, 16)) - 1
            name = "~" + syms[i][1].split("(")[0] if i >= 0 else name
        agg[name] = agg.get(name, 0.0) + float(m.group(1))
    return sorted(agg.items(), key=lambda x: -x[1])[:k]


def measure(ctx):
    out = []
    for label, flags in SCENES:
        trap = "--trap.theta" in flags
        # The trap needs a minute to fill; bulk scenes are steady after a second.
        warm, meas = ("0.1", "0.1") if ctx.quick else ("60", "5") if trap else ("1", "1")
        flags = [ctx.scene("bulk.ini") if f == "@bulk" else f for f in flags] + ["--threads", "1"]
        if ctx.quick:
            flags = [f if f != "10000" else "300" for f in flags] + (
                ["--trap.arm", "2", "--box.side", "4"] if "--trap.theta" in flags else [])
        row = csv_rows(run([ctx.bin("bench-step"), *flags, "--bench.warmup", warm,
                            "--bench.measure", meas, "--bench.header", "1"], ctx.log))[0]
        entry = {"scene": label, "ns_cpu_per_rod_step": row["ns_cpu_per_rod_step"], "profile": ""}
        if shutil.which("perf") and not ctx.quick:
            data = ctx.tmp("perf.data")
            rec = ["perf", "record", "-o", data, "-F", "999", ctx.bin("bench-step"), *flags,
                   "--bench.warmup", warm, "--bench.measure", "10" if trap else "1"]
            run(rec, ctx.log)
            text = subprocess.run(["perf", "report", "-i", data, "--no-children", "--sort", "sym",
                                   "--stdio"], capture_output=True, text=True).stdout
            entry["profile"] = "; ".join(f"{n} {p:.1f}%" for n, p in top(text, []))
        say(f"profile {label}: {entry['profile'][:80]}")
        out.append(entry)
    return out
