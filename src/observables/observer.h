// An observer reads the state on its trigger (trigger.h: every N seconds of
// simulated time, rounded to whole steps, and at the end of the run), and
// never changes it. Every output but checkpoints is one: the time series and
// its summary, XYZ snapshots, GSD frames, PNG frames, the report printed at
// the end; each is a style (style.h) that the scene switches on. The step
// loop asks each trigger() and calls observe(), and knows none by name.
// Checkpoints are Sim's own, on a trigger of its own (sim.h).
#pragma once

#include <memory>
#include <vector>

#include "output_path.h"
#include "trigger.h"

namespace abrods {

class Sim;
struct Scene;
class CheckpointOut;
class CheckpointIn;
class LammpsDeck;

class Observer {
 public:
  virtual ~Observer() = default;
  virtual const char* name() const = 0;
  // After the rods are placed, or restored from a checkpoint.
  virtual void start(const Sim&) {}
  // When it observes during the run (trigger.h); the step loop asks it.
  virtual const Trigger& trigger() const = 0;
  virtual void observe(const Sim&) = 0;
  // End of run: write and commit files.
  virtual void finish(const Sim&) {}
  // The run is stopped by a signal: what may still be written (a checkpoint).
  // Returns the files it leaves written all the same (PNG frames, each whole).
  virtual std::vector<std::string> interrupted(const Sim&) { return {}; }
  // The files it will write, checked before the first step (output_path.h).
  virtual void outputs(const Scene&, std::vector<OutputTarget>&) const {}
  // What the observer has gathered so far, for checkpoints (the time series).
  virtual void save(CheckpointOut&) const {}
  virtual void load(CheckpointIn&) {}
  // How the LAMMPS deck carries this output (export_lammps.h): add its part
  // and return true; false (the default) refuses the export of its scene.
  virtual bool to_lammps(LammpsDeck&) const { return false; }
};

// Every observer the scene calls for, in the order they observe.
std::vector<std::unique_ptr<Observer>> make_observers(const Scene& scene);

}  // namespace abrods
