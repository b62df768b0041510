// Translational diffusion D (isotropic): overdamped, a velocity
// sqrt(2 D / dt) xi added each step, so <dx^2> = 2 D dt per axis; inertial, an
// impulse m gamma sqrt(2 D dt) xi against the damping gamma = 1/tau_m.
#include <cmath>

#include "effect.h"
#include "effects/registry.h"
#include "sim.h"

namespace abrods {
namespace {

class TranslationalDiffusion : public Effect {
 public:
  TranslationalDiffusion(bool inertial, double tau_m) : inertial_(inertial), gamma_(1.0 / tau_m) {}
  const char* name() const override { return "translational-diffusion"; }
  int stage() const override { return kNoise; }
  bool acts_before_step() const override { return true; }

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
  bool inertial_;
  double gamma_;
  Rng rng_;
  std::vector<double> sigma_;
};

}  // namespace

std::unique_ptr<Effect> make_translational_diffusion(const Scene& sc) {
  bool any = false;
  for (const auto& s : sc.species) any |= s.diffusion > 0.0;
  if (!any) return nullptr;
  return std::make_unique<TranslationalDiffusion>(sc.dynamics == "inertial", sc.momentum_time);
}

}  // namespace abrods
