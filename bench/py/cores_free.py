"""How many cores a job of ours actually gets right now: two processes burn
the CPU for 3 s; their CPU time / wall time is the cores they got (2.0 on
an idle 2-core machine). Appends a row to docs/data/bench/port_cores_free.csv.
Used beside the threads measurement (port_threads), which needs two free cores."""
import csv
import multiprocessing as mp
import os
import time

from common import children_cpu

OUT = os.path.join(os.path.dirname(__file__), "..", "..", "docs", "data", "bench", "port_cores_free.csv")


def burn(t):
    end = time.time() + t
    while time.time() < end:
        pass


if __name__ == "__main__":
    load = os.getloadavg()[0]
    t0, c0 = time.time(), children_cpu()
    ps = [mp.Process(target=burn, args=(3.0,)) for _ in range(2)]
    for p in ps:
        p.start()
    for p in ps:
        p.join()
    cpu, wall = children_cpu() - c0, time.time() - t0
    new = not os.path.exists(OUT)
    with open(OUT, "a", newline="") as f:
        w = csv.writer(f)
        if new:
            w.writerow(["utc", "load1_before", "wall_s", "cpu_s", "cores_got"])
        w.writerow([time.strftime("%H:%M:%S", time.gmtime()), f"{load:.2f}", f"{wall:.2f}", f"{cpu:.2f}",
                    f"{cpu / wall:.2f}"])
    print(f"wall {wall:.2f} s, cpu {cpu:.2f} s: {cpu / wall:.2f} cores (load {load:.2f})")
