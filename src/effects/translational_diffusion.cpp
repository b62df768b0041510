// Translational diffusion D (isotropic): overdamped, a velocity
// sqrt(2 D / dt) xi added each step, so <dx^2> = 2 D dt per axis; inertial, an
// impulse m gamma sqrt(2 D dt) xi against the damping gamma = 1/tau_m.
#include <cmath>

#include "effect.h"
#include "effects/noise_effect.h"
#include "effects/registry.h"
#include "sim.h"

namespace abrods {
namespace {

class TranslationalDiffusion : public NoiseEffect {
 public:
  using NoiseEffect::NoiseEffect;
  const char* name() const override { return "translational-diffusion"; }

  void rods_created(Sim& sim) override {
    rng_ = sim.make_rng(name());
    sigma_.clear();
    for (const auto& r : sim.rods()) {
      const double d = sim.species()[size_t(r.species)].trans_diff;
      sigma_.push_back(inertial_ ? gamma_ * std::sqrt(2.0 * d * sim.dt())
                                 : std::sqrt(2.0 * d / sim.dt()));
    }
  }

  void before_step(Sim& sim) override {
    auto& rods = sim.rods();
    for (size_t i = 0; i < rods.size(); ++i) {
      if (sigma_[i] == 0.0) continue;
      b2Body* b = rods[i].body;
      const b2Vec2 kick(float(sigma_[i] * rng_.normal()), float(sigma_[i] * rng_.normal()));
      if (inertial_)
        b->ApplyLinearImpulseToCenter(b->GetMass() * kick, false);
      else
        b->SetLinearVelocity(b->GetLinearVelocity() + kick);
    }
  }

 private:
  std::vector<double> sigma_;
};

}  // namespace

std::unique_ptr<Effect> make_translational_diffusion(const Scene& sc) {
  if (!any_species(sc, [](const SpeciesDef& s) { return s.diffusion > 0.0; })) return nullptr;
  return std::make_unique<TranslationalDiffusion>(sc);
}

}  // namespace abrods
