// An effect is one physical ingredient (propulsion, a noise, a trap, walls,
// periodic wrapping) or one output (time series, snapshots). Each lives in
// its own file under effects/ or observables/, reads its own keys from the
// scene, and is created only when the scene calls for it. The step loop
// calls the per-step hooks of the effects that exist, in stage order.
#pragma once

#include <memory>
#include <vector>

#include "scene.h"

namespace abrods {

class Sim;

class Effect {
 public:
  // Within a step: geometry is declared once at set-up, drive and noise
  // write the rods' requests for the step (Rods::push), the integrator and
  // the engine move the rods, observe reads the result.
  enum Stage { kGeometry = 0, kDrive = 10, kNoise = 20, kObserve = 40 };

  virtual ~Effect() = default;
  virtual const char* name() const = 0;
  virtual int stage() const = 0;

  virtual void setup(Sim&) {}         // before the rods exist (static geometry)
  virtual void rods_created(Sim&) {}  // after the initial placement
  virtual bool acts_before_step() const { return false; }
  virtual bool acts_after_step() const { return false; }
  virtual void before_step(Sim&) {}
  virtual void after_step(Sim&) {}
  virtual void finish(Sim&) {}  // end of run: flush and commit output files
};

// Every effect the scene calls for, in stage order (effects/registry.cpp).
std::vector<std::unique_ptr<Effect>> make_effects(const Scene& scene);

}  // namespace abrods
