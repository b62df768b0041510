// Google Benchmark micro-kernels of the step.
//
// BM_SimStep: Sim::step of a bulk scene (periodic box, no trap), N rods at
// area fraction phi/100. BM_RawBox2D: the very same world driven by a bare
// loop (velocity reset along the axis + b2World::Step, nothing else), so the
// ratio of the two is all that abrods adds around Box2D for such a scene:
// the effect dispatch, the recorder's due() check and the effects present.
// With --tau inf and a walled box the only effect is propulsion, so the
// difference is the cost of the effects the scene leaves out: zero by design.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "scene.h"
#include "sim.h"

namespace {

abrods::Scene bulk(int n, double phi, const char* box, const char* tau) {
  const double side = std::sqrt(n * 0.032625 / phi);  // cm; tapered rod area 0.032625 cm^2
  const std::string ns = std::to_string(n), ss = std::to_string(side);
  // The built-in default scene has a trap and a fill; bench/scenes/bulk.ini neither.
  const char* argv[] = {"bench",      "--config",    ABRODS_BULK_INI, "--count",   ns.c_str(),
                        "--box.side", ss.c_str(),    "--box.type",    box,         "--tau",
                        tau,          "--placement", "lattice",       "--threads", "1",
                        "-q"};
  return *abrods::parse_scene(int(sizeof(argv) / sizeof(*argv)), argv);
}

void BM_SimStep(benchmark::State& st) {
  abrods::Sim sim(bulk(int(st.range(0)), st.range(1) / 100.0, "square", "inf"));
  sim.run_for(0.5);
  for (auto _ : st) sim.step();
  st.counters["rod_steps/s"] = benchmark::Counter(
      double(st.iterations()) * double(sim.rods().size()), benchmark::Counter::kIsRate);
}

void BM_RawBox2D(benchmark::State& st) {
  abrods::Sim sim(bulk(int(st.range(0)), st.range(1) / 100.0, "square", "inf"));
  sim.run_for(0.5);
  const double v = sim.species()[0].v;
  abrods::Rods& rods = sim.rods();
  abrods::Engine& engine = sim.engine_for_setup();
  for (auto _ : st) {
    for (size_t i = 0; i < rods.size(); ++i) engine.set_velocity(int(i), v * rods.axis(i), 0.0);
    engine.step(rods);
  }
  st.counters["rod_steps/s"] = benchmark::Counter(double(st.iterations()) * double(rods.size()),
                                                  benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_SimStep)->Args({1000, 10})->Args({1000, 30})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RawBox2D)->Args({1000, 10})->Args({1000, 30})->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
