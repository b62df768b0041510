// Rotational diffusion with persistence time tau: D_r = 1/tau, so that a free
// rod's orientation correlation is <cos(a(t) - a(0))> = exp(-t/tau).
//
// Each step the angle gets an increment da ~ N(0, 2 D_r dt), applied by
// turn_rod (effects/turn.h): through the contact solver, or as a direct jump
// when large, or as an angular impulse against the damping in inertial
// dynamics, which gives D_r at times >> tau_m.
#include <cmath>

#include "effect.h"
#include "effects/noise_effect.h"
#include "effects/registry.h"
#include "effects/turn.h"
#include "sim.h"

namespace abrods {
namespace {

class RotationalDiffusion : public NoiseEffect {
 public:
  using NoiseEffect::NoiseEffect;
  const char* name() const override { return "rotational-diffusion"; }

  void rods_created(Sim& sim) override {
    rng_ = sim.make_rng(name());
    sigma_.clear();
    for (const auto& r : sim.rods())
      sigma_.push_back(std::sqrt(2.0 * sim.species()[size_t(r.species)].rot_diff * sim.dt()));
  }

  void before_step(Sim& sim) override {
    auto& rods = sim.rods();
    for (size_t i = 0; i < rods.size(); ++i) {
      if (sigma_[i] == 0.0) continue;
      turn_rod(sim, rods[i].body, sigma_[i] * rng_.normal(), damping());
    }
  }

 private:
  std::vector<double> sigma_;
};

}  // namespace

std::unique_ptr<Effect> make_rotational_diffusion(const Scene& sc) {
  if (!any_species(sc, [](const SpeciesDef& s) { return std::isfinite(s.tau); })) return nullptr;
  return std::make_unique<RotationalDiffusion>(sc);
}

}  // namespace abrods
