// Shuffling: the speed along the rod's axis fluctuates, v + u(t), with u an
// Ornstein-Uhlenbeck process of standard deviation sigma (`shuffle`) and
// correlation time tau_s (`shuffle-time`): <u(t) u(0)> = sigma^2 exp(-|t|/tau_s).
// Updated exactly, u <- q u + sigma sqrt(1 - q^2) xi with q = exp(-dt/tau_s),
// and started from its stationary law, so the statistics hold from t = 0 for
// any dt. u may exceed -v: a rod then briefly backs up, as vibrated rods do.
//
// Overdamped: u e is added to the velocity the propulsion set. Inertial: a
// force m u e / tau_m, as the propulsion's, so u is a speed at times >> tau_m.
#include <cmath>

#include "checkpoint_io.h"
#include "effects/noise_effect.h"
#include "keys/catalog.h"
#include "sim.h"
#include "style.h"

namespace abrods {
namespace {

class Shuffling : public NoiseEffect {
 public:
  const char* name() const override { return "shuffling"; }

  void rods_created(Sim& sim) override {
    set_key(sim);
    rods_.clear();
    for (size_t i = 0; i < sim.rods().size(); ++i) {
      const Species& s = sim.species()[size_t(sim.rods().species[i])];
      State st;
      st.sigma = s.shuffle;
      st.q = std::exp(-sim.dt() / s.def.shuffle_time);
      st.kick = st.sigma * std::sqrt(1.0 - st.q * st.q);
      st.u = st.sigma * initial_draws(i).normal();
      rods_.push_back(st);
    }
  }

  void before_step(Sim& sim) override {
    auto& push = sim.rods().push;
    for (size_t i = 0; i < push.size(); ++i) {
      State& st = rods_[i];
      if (st.sigma == 0.0) continue;
      push[i].axial += st.u;
      st.u = st.q * st.u + st.kick * draws(sim, i).normal();
    }
  }

  void save(CheckpointOut& out) const override { out.put(rods_); }
  void load(CheckpointIn& in) override { in.get_same_size(rods_); }

 private:
  struct State {
    double sigma = 0.0, q = 0.0, kick = 0.0, u = 0.0;
  };
  std::vector<State> rods_;
};

}  // namespace

KeyGroup shuffling_keys() {
  KeyGroup g("Shuffling", "effects/shuffling.cpp");
  g.keys = {
      Key::number("shuffle", "cm/s", "0",
                  "standard deviation of the axial speed fluctuation (Ornstein-Uhlenbeck)")
          .range(0, 100)
          .note("0 = off")
          .to(&SpeciesDef::shuffle),
      Key::number("shuffle-time", "s", "0.05", "correlation time of the axial speed fluctuation")
          .range(1e-6, 1e6)
          .to(&SpeciesDef::shuffle_time),
  };
  return g;
}

std::unique_ptr<Effect> make_shuffling(const Scene& sc) {
  if (!any_species(sc, [](const SpeciesDef& s) { return s.shuffle > 0.0; })) return nullptr;
  return std::make_unique<Shuffling>();
}

ABRODS_STYLE(shuffling,
             Style{Style::Kind::kEffect, "shuffling", 106, {}, shuffling_keys, make_shuffling, {}})

}  // namespace abrods
