// Translational diffusion D (isotropic): overdamped, a velocity
// sqrt(2 D / dt) xi added each step, so <dx^2> = 2 D dt per axis; inertial, an
// impulse m gamma sqrt(2 D dt) xi against the damping gamma = 1/tau_m.
#include <cmath>

#include "effect.h"
#include "effects/noise_effect.h"
#include "keys/catalog.h"
#include "sim.h"
#include "style.h"

namespace abrods {
namespace {

class TranslationalDiffusion : public NoiseEffect {
 public:
  const char* name() const override { return "translational-diffusion"; }

  void rods_created(Sim& sim) override {
    set_key(sim);
    sigma_.clear();
    for (int s : sim.rods().species)
      sigma_.push_back(std::sqrt(2.0 * sim.species()[size_t(s)].trans_diff / sim.dt()));
  }

  void before_step(Sim& sim) override {
    auto& push = sim.rods().push;
    for (size_t i = 0; i < push.size(); ++i) {
      if (sigma_[i] == 0.0) continue;
      KeyedRng rng = draws(sim, i);
      const double kx = rng.normal(), ky = rng.normal();
      push[i].velocity += Vec2d{sigma_[i] * kx, sigma_[i] * ky};
    }
  }

 private:
  std::vector<double> sigma_;
};

}  // namespace

KeyGroup translational_keys() {
  KeyGroup g("Translational diffusion", "effects/translational_diffusion.cpp");
  g.keys = {Key::number("diffusion", "cm^2/s", "0", "translational diffusion coefficient")
                .range(0, 1)
                .note("0 = off")
                .to(&SpeciesDef::diffusion)};
  return g;
}

std::unique_ptr<Effect> make_translational_diffusion(const Scene& sc) {
  if (!any_species(sc, [](const SpeciesDef& s) { return s.diffusion > 0.0; })) return nullptr;
  return std::make_unique<TranslationalDiffusion>();
}

ABRODS_STYLE(translational_diffusion, Style{Style::Kind::kEffect,
                                            "translational_diffusion",
                                            104,
                                            {},
                                            translational_keys,
                                            make_translational_diffusion,
                                            {}})

}  // namespace abrods
