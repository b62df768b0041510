// bench-step: the wall time of Sim::step for one scene, and the memory it
// holds. Simulates --bench.warmup seconds first (contacts form, the trap
// starts to fill), then times --bench.measure seconds of steps. Prints one
// CSV row (header with --bench.header 1):
//   rods, steps, wall_s, ns_per_rod_step, mrod_steps_per_s, rss_base_kb,
//   rss_peak_kb, bytes_per_rod, max_overlap_mm, cpu_s, ns_cpu_per_rod_step,
//   p90_overlap_mm, rod_s_per_cpu_s (simulated rod-seconds per CPU-second)
// cpu_s is this process's user + system time over the timed steps: on a
// shared machine it leaves out the time other jobs held the core.
// rss_base is the resident memory before the Sim exists, so bytes_per_rod is
// what the rods cost (bodies, fixtures, contacts, tree, effects' arrays).
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "bench_args.h"
#include "observables/contact_overlap.h"
#include "sim.h"

namespace {
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
}  // namespace

int main(int argc, char** argv) {
  try {
    const auto args = abrods::bench::parse_args(argc, argv);
    if (args.num("header", 0) != 0)
      std::puts(
          "rods,steps,wall_s,ns_per_rod_step,mrod_steps_per_s,rss_base_kb,rss_peak_kb,"
          "bytes_per_rod,max_overlap_mm,cpu_s,ns_cpu_per_rod_step,p90_overlap_mm,rod_s_per_cpu_s");
    const long base = abrods::bench::proc_status_kb("VmRSS");
    abrods::Sim sim(args.scene);
    sim.run_for(args.num("warmup", 1.0));
    const long steps = std::lround(args.num("measure", 2.0) / sim.dt());
    const double c0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    for (long k = 0; k < steps; ++k) sim.step();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = cpu_seconds() - c0;
    const long peak = abrods::bench::proc_status_kb("VmHWM");
    const double n = double(sim.rods().size());
    const double rod_steps = n * double(steps);
    const auto depth = abrods::measure_overlaps(sim).depths;
    const double p90 = depth.empty() ? 0.0 : depth[size_t(0.9 * double(depth.size() - 1))];
    std::printf("%zu,%ld,%.6f,%.2f,%.4f,%ld,%ld,%.0f,%.5f,%.4f,%.2f,%.5f,%.1f\n", sim.rods().size(),
                steps, wall, 1e9 * wall / rod_steps, rod_steps / wall / 1e6, base, peak,
                1024.0 * double(peak - base) / n, depth.empty() ? 0.0 : depth.back(), cpu,
                1e9 * cpu / rod_steps, p90, rod_steps * sim.dt() / cpu);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bench-step: " << e.what() << "\n";
    return 2;
  }
}
