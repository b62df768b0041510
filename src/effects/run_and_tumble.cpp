// Run-and-tumble: a rod alternates runs, at its free speed v along its axis,
// and tumbles, at `tumble-speed` (0 by default: it does not propel), with
// exponentially distributed durations of means `run-time` and `tumble-time`.
// At the start of a tumble a new direction is drawn uniformly, and the rod
// turns toward it at a steady rate over the tumble's whole duration, reaching
// it as the tumble ends: the turn goes through turn_rod, so neighbours and
// walls can resist it as they resist any rotation, and a free rod ends each
// tumble with a uniformly random direction.
//
// Each rod keeps a continuous-time clock: a step split between running and
// tumbling propels for its running share only, so the time fractions are
// exactly t_run / (t_run + t_tumble) and t_tumble / (t_run + t_tumble) for any
// dt. The states start from their stationary law (memoryless durations).
//
// The propulsion has set v e; this effect removes (v - v_tumble) e for the
// tumbling share of the step (overdamped), or applies the matching force
// against the damping (inertial).
#include <cmath>

#include "checkpoint_io.h"
#include "effects/noise_effect.h"
#include "keys/catalog.h"
#include "sim.h"
#include "style.h"
#include "units.h"

namespace abrods {
namespace {

class RunAndTumble : public NoiseEffect {
 public:
  const char* name() const override { return "run-and-tumble"; }

  void rods_created(Sim& sim) override {
    set_key(sim);
    rods_.clear();
    const Rods& rods = sim.rods();
    for (size_t i = 0; i < rods.size(); ++i) {
      const Species& s = sim.species()[size_t(rods.species[i])];
      State st;
      st.run = s.def.run_time;
      st.tumble = s.def.tumble_time;
      st.slowdown = s.v - s.tumble_speed;
      if (std::isfinite(st.run)) {
        KeyedRng rng = initial_draws(i);
        const bool running = rng.uniform() < st.run / (st.run + st.tumble);
        if (running)
          st.left = exponential(st.run, rng);
        else
          start_tumble(st, rods.angle[i], rng);
      }
      rods_.push_back(st);
    }
  }

  void before_step(Sim& sim) override {
    const double dt = sim.dt();
    Rods& rods = sim.rods();
    for (size_t i = 0; i < rods.size(); ++i) {
      State& st = rods_[i];
      if (!std::isfinite(st.run)) continue;
      KeyedRng rng = draws(sim, i);
      double left = dt, tumbling = 0.0, da = 0.0;
      while (st.left <= left) {
        if (st.tumbling) {
          tumbling += st.left;
          da += st.rate * st.left;
        }
        left -= st.left;
        if (st.tumbling) {
          st.tumbling = 0;
          st.left = exponential(st.run, rng);
        } else {
          start_tumble(st, rods.angle[i] + da, rng);
        }
      }
      if (st.tumbling) {
        tumbling += left;
        da += st.rate * left;
      }
      st.left -= left;
      if (tumbling > 0.0) rods.push[i].axial -= st.slowdown * tumbling / dt;
      rods.push[i].turn += da;
    }
  }

  void save(CheckpointOut& out) const override { out.put(rods_); }
  void load(CheckpointIn& in) override { in.get_same_size(rods_); }

 private:
  struct State {
    double run = INFINITY, tumble = 0.0, slowdown = 0.0;
    int64_t tumbling = 0;  // a flag, 8 bytes wide: no padding, so a checkpoint holds only values
    double left = 0.0;     // s left in the current run or tumble
    double rate = 0.0;     // rad/s, the current tumble's turning rate
  };

  static double exponential(double mean, KeyedRng& rng) {
    return -mean * std::log(1.0 - rng.uniform());
  }

  static void start_tumble(State& st, double angle, KeyedRng& rng) {
    st.tumbling = 1;
    st.left = exponential(st.tumble, rng);
    const double target = units::kPi * (2.0 * rng.uniform() - 1.0);
    st.rate = std::remainder(target - angle, 2.0 * units::kPi) / st.left;
  }

  std::vector<State> rods_;
};

}  // namespace

KeyGroup run_and_tumble_keys() {
  KeyGroup g("Run and tumble", "effects/run_and_tumble.cpp");
  g.keys = {
      Key::number("run-time", "s", "inf", "mean run duration; inf = no tumbles")
          .above(0.0)
          .word("inf", INFINITY)
          .to(&SpeciesDef::run_time),
      Key::number("tumble-time", "s", "0.5", "mean tumble duration")
          .range(1e-6, 1e6)
          .to(&SpeciesDef::tumble_time),
      Key::number("tumble-speed", "cm/s", "0", "axial speed while tumbling")
          .range(0, 100)
          .to(&SpeciesDef::tumble_speed),
  };
  return g;
}

std::unique_ptr<Effect> make_run_and_tumble(const Scene& sc) {
  if (!any_species(sc, [](const SpeciesDef& s) { return std::isfinite(s.run_time); }))
    return nullptr;
  return std::make_unique<RunAndTumble>();
}

ABRODS_STYLE(run_and_tumble, Style{Style::Kind::kEffect,
                                   "run_and_tumble",
                                   107,
                                   {},
                                   run_and_tumble_keys,
                                   make_run_and_tumble,
                                   {}})

}  // namespace abrods
