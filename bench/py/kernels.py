"""Google Benchmark micro-kernels: Sim::step against a bare Box2D loop on the
same world (bench/kernels.cpp), interleaved repetitions."""
import json

from common import run


def measure(ctx):
    reps = "1" if ctx.quick else "5"
    text = run([ctx.bin("bench-kernels"), "--benchmark_format=json",
                f"--benchmark_min_time={'0.05' if ctx.quick else '0.5'}",
                f"--benchmark_repetitions={reps}", "--benchmark_enable_random_interleaving=true",
                "--benchmark_report_aggregates_only=false"], ctx.log)
    data = json.loads(text)
    out = []
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        if reps != "1" and b.get("run_type") != "aggregate":
            continue
        out.append({"name": b["run_name"], "cpu_time_us": f"{b['cpu_time']:.2f}",
                    "rod_steps_per_s": f"{b['rod_steps/s']:.0f}"})
    return out
