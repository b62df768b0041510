// An effect is one physical ingredient (propulsion, a noise, a trap, walls).
// Each lives in its own file under effects/, declares its keys in a table
// beside its code, and is created only when the scene calls for it. The step
// loop calls the per-step hooks of the effects that exist, in stage order.
// Outputs are observers (observables/observer.h), not effects.
#pragma once

#include <memory>
#include <vector>

#include "scene.h"

namespace abrods {

class Sim;
class CheckpointOut;
class CheckpointIn;
class LammpsDeck;

class Effect {
 public:
  // Within a step: geometry is declared once at set-up, drive and noise
  // write the rods' requests for the step (Rods::push), the integrator and
  // the engine move the rods.
  enum Stage { kGeometry = 0, kDrive = 10, kNoise = 20 };

  virtual ~Effect() = default;
  virtual const char* name() const = 0;
  virtual int stage() const = 0;

  virtual void setup(Sim&) {}         // before the rods exist (static geometry)
  virtual void rods_created(Sim&) {}  // after the initial placement
  virtual bool acts_before_step() const { return false; }
  virtual bool acts_after_step() const { return false; }
  virtual void before_step(Sim&) {}
  virtual void after_step(Sim&) {}
  // Per-rod state carried from step to step (a tumble under way), for
  // checkpoints; set up by rods_created() first, then overwritten.
  virtual void save(CheckpointOut&) const {}
  virtual void load(CheckpointIn&) {}
  // How the LAMMPS deck carries this effect (export_lammps.h): add its part
  // and return true; false (the default) refuses the export of its scene.
  virtual bool to_lammps(LammpsDeck&) const { return false; }
};

// Every effect the scene calls for, in stage order (effects/registry.cpp).
std::vector<std::unique_ptr<Effect>> make_effects(const Scene& scene);

}  // namespace abrods
