// Propulsion: each rod is driven along its axis e = (cos a, sin a), toward
// its pointed end, at free speed v: a request of axial speed v (rods.h),
// which the integrator makes a velocity (overdamped) or the force
// m v e / tau_m against the damping (inertial).
#include <cmath>

#include "effect.h"
#include "export_lammps.h"
#include "keys/catalog.h"
#include "sim.h"
#include "style.h"

namespace abrods {
namespace {

class Propulsion : public Effect {
 public:
  const char* name() const override { return "propulsion"; }
  int stage() const override { return kDrive; }
  bool acts_before_step() const override { return true; }
  bool to_lammps(LammpsDeck& deck) const override {
    for (size_t s = 0; s < deck.species().size(); ++s) deck.drive(s, deck.species()[s].v);
    return true;
  }

  void rods_created(Sim& sim) override {
    speed_.clear();
    for (int s : sim.rods().species) speed_.push_back(sim.species()[size_t(s)].v);
  }

  void before_step(Sim& sim) override {
    auto& push = sim.rods().push;
    for (size_t i = 0; i < push.size(); ++i) push[i].axial += speed_[i];
  }

 private:
  std::vector<double> speed_;
};

}  // namespace

KeyGroup propulsion_keys() {
  KeyGroup g("Propulsion", "effects/propulsion.cpp");
  g.keys = {
      Key::number("v", "cm/s", "0.34", "free speed along the rod axis, toward the pointed end")
          .range(0, 100)
          .to(&SpeciesDef::v)};
  return g;
}

std::unique_ptr<Effect> make_propulsion(const Scene& sc) {
  // Passive rods need no drive: the integrator resets overdamped velocities.
  for (const auto& s : sc.species)
    if (s.v > 0.0) return std::make_unique<Propulsion>();
  return nullptr;
}

ABRODS_STYLE(propulsion,
             Style{
                 Style::Kind::kEffect, "propulsion", 102, {}, propulsion_keys, make_propulsion, {}})

}  // namespace abrods
