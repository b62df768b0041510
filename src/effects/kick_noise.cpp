// Kick noise (see kick_noise.h for the model and its D_r). Each rod's impacts
// fall at its own random phase of the drive cycle (rods do not all land at
// once); within a step the rod turns by the exact integral of its piecewise
// constant omega, so the orientation statistics do not depend on dt vs 1/f.
#include "effects/kick_noise.h"

#include <cmath>
#include <stdexcept>

#include "checkpoint_io.h"
#include "effects/noise_effect.h"
#include "keys/catalog.h"
#include "sim.h"
#include "style.h"
#include "units.h"

namespace abrods {

double kick_plate_speed(const SpeciesDef& s) {
  const KickConfig& k = s.configs.get<KickConfig>();
  return k.gamma * kGravityCmPerS2 / (2.0 * units::kPi * k.drive_frequency);
}

double kick_mean_square_speed(const SpeciesDef& s) {
  const double v0 = kick_plate_speed(s);
  return s.configs.get<KickConfig>().speed == KickSpeed::kPhase ? 0.5 * v0 * v0 : v0 * v0;
}

double kick_persistence_time(const SpeciesDef& s) {
  const KickConfig& k = s.configs.get<KickConfig>();
  return k.persistence > 0.0 ? k.persistence : 1.0 / k.drive_frequency;
}

double kick_friction_epsilon(const SpeciesDef& s) {
  const KickConfig& k = s.configs.get<KickConfig>();
  return 3.0 * k.base_friction * (1.0 + k.base_restitution) / s.shape.length_cm;
}

double kick_rot_diffusion(const SpeciesDef& s) {
  const KickConfig& k = s.configs.get<KickConfig>();
  const double tk = kick_persistence_time(s);
  return 0.5 * k.drive_frequency * k.epsilon * k.epsilon * kick_mean_square_speed(s) * tk * tk;
}

double kick_friction_rot_diffusion(const SpeciesDef& s) {
  const KickConfig& k = s.configs.get<KickConfig>();
  if (k.speed != KickSpeed::kPeak)
    throw std::invalid_argument("kick_friction_rot_diffusion: derived for kick-speed = peak");
  const double v0 = kick_plate_speed(s), ratio = k.epsilon / kick_friction_epsilon(s);
  return 0.625 * v0 * v0 / k.drive_frequency * k.epsilon * k.epsilon * std::pow(ratio, 4);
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
      const KickConfig& k = d.configs.get<KickConfig>();
      State st;
      st.epsilon = k.epsilon;
      st.period = 1.0 / k.drive_frequency;
      st.v0 = kick_plate_speed(d);
      st.phase = k.speed == KickSpeed::kPhase;
      st.decay = k.persistence;
      // Coulomb friction over an impact of normal impulse m v (1 + e) on a
      // uniform rod (I = m l^2 / 12, lever arm l / 4 on average) changes its
      // spin by at most 3 mu (1 + e) v / l: per unit v_rel, this.
      st.friction = st.decay < 0.0 ? kick_friction_epsilon(d) : 0.0;
      if (st.epsilon > 0.0) {
        KeyedRng rng = initial_draws(i);
        double v = 0.0;
        st.omega = draw(st, rng, v);
        // Decaying kicks start at the stationary variance of their sum,
        // f <omega_k^2> tau_k / 2, so that the statistics hold from t = 0.
        if (st.decay > 0.0) st.omega *= std::sqrt(0.5 * st.decay / st.period);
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
        da += advance(st, st.to_next);
        left -= st.to_next;
        // At an impact: base friction stops the old spin (held kicks), or
        // takes off what Coulomb friction can (friction), or the new kick adds
        // to what is left of the earlier ones (decaying kicks).
        double v = 0.0;
        const double kick = draw(st, rng, v);
        if (st.decay == 0.0) {
          st.omega = kick;
        } else if (st.decay < 0.0) {
          const double stop = st.friction * v;
          st.omega = std::copysign(std::max(std::fabs(st.omega) - stop, 0.0), st.omega) + kick;
        } else {
          st.omega += kick;
        }
        st.to_next = st.period;
      }
      da += advance(st, left);
      st.to_next -= left;
      push[i].turn += da;
    }
  }

  void save(CheckpointOut& out) const override { out.put(rods_); }
  void load(CheckpointIn& in) override { in.get_same_size(rods_); }

 private:
  struct State {
    double epsilon = 0.0, period = 0.0, v0 = 0.0;
    int64_t phase = 0;      // a flag, 8 bytes wide: no padding, so a checkpoint holds only values
    double decay = 0.0;     // s, kick persistence; 0 = held to the next impact; < 0 friction
    double friction = 0.0;  // cm^-1: the spin an impact's friction removes, per unit v_rel
    double omega = 0.0;     // rad/s now
    double to_next = 0.0;   // s to the next impact
  };

  // The exact turn over `span` s without an impact, and omega at its end.
  static double advance(State& st, double span) {
    if (st.decay <= 0.0) return st.omega * span;  // airborne between impacts: no friction
    const double keep = std::exp(-span / st.decay);
    const double turn = st.omega * st.decay * (1.0 - keep);
    st.omega *= keep;
    return turn;
  }

  // One impact: its kick, and its v_rel in `v`.
  static double draw(const State& st, KeyedRng& rng, double& v) {
    const double sign = rng.uniform() < 0.5 ? -1.0 : 1.0;
    v = st.phase ? st.v0 * std::fabs(std::sin(2.0 * units::kPi * rng.uniform())) : st.v0;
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
          .to_config<SpeciesDef>(&KickConfig::epsilon),
      Key::number("drive-frequency", "Hz", "200", "shaking frequency f, one kick per cycle")
          .range(1, 1e5)
          .to_config<SpeciesDef>(&KickConfig::drive_frequency),
      Key::number("gamma", "1", "7", "reduced acceleration Gamma = a0 (2 pi f)^2 / g")
          .range(0, 1e3)
          .to_config<SpeciesDef>(&KickConfig::gamma),
      Key::choice("kick-speed", {"peak", "phase"}, "peak",
                  "v_rel = a0 2 pi f (peak) or a0 2 pi f |sin phi|, phi random (phase)")
          .to_config<SpeciesDef>(&KickConfig::speed),
      Key::number("kick-persistence", "s", "cycle",
                  "how long a kick's spin lasts: cycle = until the next impact, which stops it; "
                  "friction = each impact's Coulomb friction takes off at most 3 mu_b (1 + e_b) "
                  "v_rel / l, so strong kicks add up (docs/noise-models.md); a time tau_k = "
                  "kicks add up and decay as exp(-t/tau_k)")
          .above(0.0)
          .at_most(1e3)
          .word("cycle", 0.0)
          .word("friction", -1.0)
          .to_config<SpeciesDef>(&KickConfig::persistence),
      Key::number("base-friction", "1", "0.03",
                  "kick-persistence = friction: rod-base friction coefficient mu_b (the paper's)")
          .range(0, 10)
          .to_config<SpeciesDef>(&KickConfig::base_friction),
      Key::number("base-restitution", "1", "0.1",
                  "kick-persistence = friction: rod-base restitution e_b (the paper's)")
          .range(0, 1)
          .to_config<SpeciesDef>(&KickConfig::base_restitution),
  };
  return g;
}

std::unique_ptr<Effect> make_kick_noise(const Scene& sc) {
  if (!any_species(sc,
                   [](const SpeciesDef& s) { return s.configs.get<KickConfig>().epsilon > 0.0; }))
    return nullptr;
  return std::make_unique<KickNoise>();
}

ABRODS_STYLE(kick_noise,
             Style{
                 Style::Kind::kEffect, "kick_noise", 105, {}, kick_noise_keys, make_kick_noise, {}})

}  // namespace abrods
