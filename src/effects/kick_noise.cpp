// Kick noise (see kick_noise.h for the model and its D_r). Each rod's impacts
// fall at its own random phase of the drive cycle (rods do not all land at
// once); within a step the rod turns by the exact integral of its piecewise
// constant omega, so the orientation statistics do not depend on dt vs 1/f.
#include "effects/kick_noise.h"

#include <cmath>

#include "checkpoint_io.h"
#include "effects/noise_effect.h"
#include "effects/registry.h"
#include "keys/catalog.h"
#include "sim.h"
#include "units.h"

namespace abrods {

double kick_plate_speed(const SpeciesDef& s) {
  return s.gamma * kGravityCmPerS2 / (2.0 * units::kPi * s.drive_frequency);
}

double kick_mean_square_speed(const SpeciesDef& s) {
  const double v0 = kick_plate_speed(s);
  return s.kick_speed == "phase" ? 0.5 * v0 * v0 : v0 * v0;
}

double kick_rot_diffusion(const SpeciesDef& s) {
  return s.epsilon * s.epsilon * kick_mean_square_speed(s) / (2.0 * s.drive_frequency);
}

namespace {

class KickNoise : public NoiseEffect {
 public:
  const char* name() const override { return "kick-noise"; }

  void rods_created(Sim& sim) override {
    set_key(sim);
    rods_.clear();
    for (size_t i = 0; i < sim.rods().size(); ++i) {
      const SpeciesDef& d = sim.species()[size_t(sim.rods().species[i])].def;
      State st;
      st.epsilon = d.epsilon;
      st.period = 1.0 / d.drive_frequency;
      st.v0 = kick_plate_speed(d);
      st.phase = d.kick_speed == "phase";
      if (st.epsilon > 0.0) {
        KeyedRng rng = initial_draws(i);
        st.omega = draw(st, rng);
        st.to_next = st.period * rng.uniform();
      }
      rods_.push_back(st);
    }
  }

  void before_step(Sim& sim) override {
    const double dt = sim.dt();
    auto& push = sim.rods().push;
    for (size_t i = 0; i < push.size(); ++i) {
      State& st = rods_[i];
      if (st.epsilon == 0.0) continue;
      KeyedRng rng = draws(sim, i);
      double left = dt, da = 0.0;
      while (st.to_next <= left) {
        da += st.omega * st.to_next;
        left -= st.to_next;
        st.omega = draw(st, rng);
        st.to_next = st.period;
      }
      da += st.omega * left;
      st.to_next -= left;
      push[i].turn += da;
    }
  }

  void save(CheckpointOut& out) const override { out.put(rods_); }
  void load(CheckpointIn& in) override {
    const size_t n = rods_.size();
    in.get(rods_);
    if (rods_.size() != n) in.fail("its rods do not match the scene's");
  }

 private:
  struct State {
    double epsilon = 0.0, period = 0.0, v0 = 0.0;
    int64_t phase = 0;     // a flag, 8 bytes wide: no padding, so a checkpoint holds only values
    double omega = 0.0;    // rad/s, until the next impact
    double to_next = 0.0;  // s to the next impact
  };

  static double draw(const State& st, KeyedRng& rng) {
    const double sign = rng.uniform() < 0.5 ? -1.0 : 1.0;
    const double v =
        st.phase ? st.v0 * std::fabs(std::sin(2.0 * units::kPi * rng.uniform())) : st.v0;
    return sign * st.epsilon * v;
  }

  std::vector<State> rods_;
};

}  // namespace

KeyGroup kick_noise_keys() {
  KeyGroup g("Kick noise", "effects/kick_noise.cpp");
  g.keys = {
      Key::number("epsilon", "cm^-1", "0",
                  "angular kick omega = +-epsilon v_rel at each base/lid impact")
          .range(0, 1e3)
          .note("0 = off")
          .to(&SpeciesDef::epsilon),
      Key::number("drive-frequency", "Hz", "200", "shaking frequency f, one kick per cycle")
          .range(1, 1e5)
          .to(&SpeciesDef::drive_frequency),
      Key::number("gamma", "1", "7", "reduced acceleration Gamma = a0 (2 pi f)^2 / g")
          .range(0, 1e3)
          .to(&SpeciesDef::gamma),
      Key::choice("kick-speed", {"peak", "phase"}, "peak",
                  "v_rel = a0 2 pi f (peak) or a0 2 pi f |sin phi|, phi random (phase)")
          .to(&SpeciesDef::kick_speed),
  };
  return g;
}

std::unique_ptr<Effect> make_kick_noise(const Scene& sc) {
  if (!any_species(sc, [](const SpeciesDef& s) { return s.epsilon > 0.0; })) return nullptr;
  return std::make_unique<KickNoise>();
}

}  // namespace abrods
