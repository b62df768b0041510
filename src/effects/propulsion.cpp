// Propulsion: each rod is driven along its axis e = (cos a, sin a), toward
// its pointed end, at free speed v.
//
// Overdamped (default): the velocity is reset every step to v e (the noise
// effects add to it), and the angular velocity to zero. Box2D's contact solver
// then removes what contacts forbid, so contact forces act within one step and
// leave no momentum behind: the overdamped limit of hard, frictional rods.
//
// Inertial: a force F = m v e / tau_m against the linear damping 1/tau_m set
// on each rod, so that a free rod relaxes to speed v in a time tau_m.
#include <cmath>

#include "effect.h"
#include "effects/registry.h"
#include "sim.h"

namespace abrods {
namespace {

class Propulsion : public Effect {
 public:
  explicit Propulsion(bool inertial, double tau_m) : inertial_(inertial), gamma_(1.0 / tau_m) {}
  const char* name() const override { return "propulsion"; }
  int stage() const override { return kDrive; }
  bool acts_before_step() const override { return true; }

  void rods_created(Sim& sim) override {
    speed_.clear();
    for (const auto& r : sim.rods()) speed_.push_back(float(sim.species()[size_t(r.species)].v));
  }

  void before_step(Sim& sim) override {
    auto& rods = sim.rods();
    for (size_t i = 0; i < rods.size(); ++i) {
      b2Body* b = rods[i].body;
      const b2Rot& q = b->GetTransform().q;
      const float v = speed_[i];
      if (inertial_) {
        if (v != 0.0f)
          b->ApplyForceToCenter(float(gamma_) * b->GetMass() * v * b2Vec2(q.c, q.s), false);
      } else {
        b->SetLinearVelocity(v * b2Vec2(q.c, q.s));
        b->SetAngularVelocity(0.0f);
      }
    }
  }

 private:
  bool inertial_;
  double gamma_;
  std::vector<float> speed_;
};

}  // namespace

std::unique_ptr<Effect> make_propulsion(const Scene& sc) {
  const bool inertial = sc.dynamics == "inertial";
  bool any_active = false;
  for (const auto& s : sc.species) any_active |= s.v > 0.0;
  // Overdamped rods need the reset even when passive; inertial passive rods need nothing.
  if (inertial && !any_active) return nullptr;
  return std::make_unique<Propulsion>(inertial, sc.momentum_time);
}

}  // namespace abrods
