// The common frame of a per-step noise effect: it acts before each step in
// the noise stage (after the drive has set velocities), knows the run's
// dynamics, and owns a random stream of its own.
#pragma once

#include <box2d/box2d.h>

#include "effect.h"
#include "random.h"
#include "scene.h"

namespace abrods {

class NoiseEffect : public Effect {
 public:
  explicit NoiseEffect(const Scene& sc)
      : inertial_(sc.dynamics == "inertial"), gamma_(1.0 / sc.momentum_time) {}
  int stage() const override { return kNoise; }
  bool acts_before_step() const override { return true; }

 protected:
  // Adds dv (internal units/s) to a rod's speed along its axis: directly when
  // overdamped; as the force m dv / tau_m against the damping when inertial,
  // the propulsion's own form, so dv is a speed at times >> tau_m.
  void push_along_axis(b2Body* b, double dv) const {
    const b2Rot& q = b->GetTransform().q;
    const b2Vec2 e(q.c, q.s);
    if (inertial_)
      b->ApplyForceToCenter(float(gamma_ * dv) * b->GetMass() * e, false);
    else
      b->SetLinearVelocity(b->GetLinearVelocity() + float(dv) * e);
  }
  // The damping rate that impulses and forces act against: 1/tau_m when
  // inertial; 0 when overdamped, where effects set velocities instead.
  double damping() const { return inertial_ ? gamma_ : 0.0; }

  bool inertial_;
  double gamma_;
  Rng rng_;
};

// Whether any species of the scene calls for an effect.
template <class Pred>
bool any_species(const Scene& sc, Pred calls_for) {
  for (const auto& s : sc.species)
    if (calls_for(s)) return true;
  return false;
}

}  // namespace abrods
