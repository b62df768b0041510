// Rotational diffusion with persistence time tau: D_r = 1/tau, so that a free
// rod's orientation correlation is <cos(a(t) - a(0))> = exp(-t/tau).
//
// Each step the angle gets an increment da ~ N(0, 2 D_r dt), a turn request
// that the integrator (integrator.h) gives the contact solver, or applies as
// a direct jump when large, or as an angular impulse against the damping in
// inertial dynamics, which gives D_r at times >> tau_m.
#include <cmath>

#include "effect.h"
#include "effects/noise_effect.h"
#include "export_lammps.h"
#include "keys/catalog.h"
#include "sim.h"
#include "style.h"

namespace abrods {
namespace {

class RotationalDiffusion : public NoiseEffect {
 public:
  const char* name() const override { return "rotational-diffusion"; }
  bool to_lammps(LammpsDeck& deck) const override {
    for (size_t s = 0; s < deck.species().size(); ++s)
      deck.rotational_diffusion(s, deck.species()[s].rot_diff);
    return true;
  }

  void rods_created(Sim& sim) override {
    set_key(sim);
    sigma_.clear();
    for (int s : sim.rods().species)
      sigma_.push_back(std::sqrt(2.0 * sim.species()[size_t(s)].rot_diff * sim.dt()));
  }

  void before_step(Sim& sim) override {
    auto& push = sim.rods().push;
    for (size_t i = 0; i < push.size(); ++i) {
      if (sigma_[i] == 0.0) continue;
      push[i].turn += sigma_[i] * draws(sim, i).normal();
    }
  }

 private:
  std::vector<double> sigma_;
};

}  // namespace

KeyGroup rotational_keys() {
  KeyGroup g("Rotational diffusion", "effects/rotational_diffusion.cpp");
  g.keys = {
      Key::number("tau", "s", "0.16", "persistence time, D_r = 1/tau; inf = no rotational noise")
          .above(0.0)
          .word("inf", INFINITY)
          .to(&SpeciesDef::tau)};
  return g;
}

std::unique_ptr<Effect> make_rotational_diffusion(const Scene& sc) {
  if (!any_species(sc, [](const SpeciesDef& s) { return std::isfinite(s.tau); })) return nullptr;
  return std::make_unique<RotationalDiffusion>();
}

ABRODS_STYLE(rotational_diffusion, Style{Style::Kind::kEffect,
                                         "rotational_diffusion",
                                         103,
                                         {},
                                         rotational_keys,
                                         make_rotational_diffusion,
                                         {}})

}  // namespace abrods
