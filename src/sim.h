// The simulation state and the step loop. The loop knows no effect by name:
// it calls, in stage order, exactly the effects and observables that the
// scene switched on (see effect.h), so an effect a scene leaves out costs
// nothing. Effects see the rods (rods.h) and declare static geometry; the
// engine (engine/engine.h) and the integrator (integrator.h) are the only
// code that moves them.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "box/box.h"
#include "engine/engine.h"
#include "integrator.h"
#include "keyed_rng.h"
#include "random.h"
#include "recorder.h"
#include "rod_shape.h"
#include "rods.h"
#include "scene.h"
#include "static_geometry.h"
#include "trigger.h"

namespace abrods {

class Effect;
class Observer;
class CheckpointOut;
class CheckpointIn;

// Box2D keeps at most B2_MAX_WORKERS (64) workers' contexts.
inline constexpr int kMostThreads = 64;
// More steps than this would not end in any reasonable time.
inline constexpr double kMostSteps = 1e9;

// The number of dt steps in `seconds`, which must be finite, >= 0 and at
// most kMostSteps steps (SceneError otherwise). A time that is not a whole
// number of steps is rounded to the nearest, and `note` says so ("" when
// whole): 1.011 s at dt 0.02 s runs 51 steps, 1.02 s, and the run says it.
// `what` names the input in messages ("--duration", "run: seconds").
long steps_in(const std::string& what, double seconds, double dt, std::string& note);

struct Species {
  SpeciesDef def;
  RodShape shape;
  double v = 0.0;             // internal units/s
  double rot_diff = 0.0;      // D_r, 1/s
  double trans_diff = 0.0;    // internal units^2/s
  double shuffle = 0.0;       // std of the axial speed fluctuation, internal units/s
  double tumble_speed = 0.0;  // axial speed while tumbling, internal units/s
  int count = 0;
};

// A V-shaped trap: apex, unit bisector pointing into the opening, half-angle.
struct TrapGeometry {
  Vec2d apex;
  Vec2d axis;
  double half_angle = 0.0;
  double arm = 0.0;              // internal units
  double area = 0.0;             // A_t = L^2 sin(theta) / 2, internal units^2
  double rest_speed = 0.0;       // internal units/s
  bool contains(Vec2d p) const;  // inside the triangle apex + the two arm tips
  // How far p lies outside that triangle (0 inside), internal units.
  double distance_outside(Vec2d p) const;
  // The two arm tips, at +-half_angle from the axis.
  std::array<Vec2d, 2> tips() const;
  // eta's N0: inside, and slower than rest_speed (a speed over a sample interval).
  bool at_rest(Vec2d p, double speed) const { return speed < rest_speed && contains(p); }
};

class Sim {
 public:
  explicit Sim(const Scene& scene);
  ~Sim();
  Sim(const Sim&) = delete;
  Sim& operator=(const Sim&) = delete;

  void step();
  void run_for(double seconds);
  // End of run: the observers write and commit their files.
  void finish();
  // Stopped by a signal: observers write what they still may (a checkpoint).
  // Returns the files that stay written all the same (PNG frames).
  std::vector<std::string> interrupt();
  // The time series (always kept; observables/registry.cpp).
  const Recorder& recorder() const { return *recorder_; }

  const Scene& scene() const { return scene_; }
  double time() const { return time_; }
  long steps() const { return steps_; }
  long steps_run() const { return steps_ - first_step_; }  // by this process (after a resume)
  // Box2D steps taken by this process: steps_run() unless engine.turn-sweep
  // split some steps; and the most parts one step was split into.
  long engine_steps_run() const { return engine_steps_; }
  int largest_split() const { return largest_split_; }
  double dt() const { return scene_.dt; }

  Rods& rods() { return rods_; }
  const Rods& rods() const { return rods_; }
  const std::vector<Species>& species() const { return species_; }
  const RodShape& shape_of(int rod) const {
    return species_[size_t(rods_.species[size_t(rod)])].shape;
  }
  const Box& box() const { return *box_; }
  const std::optional<TrapGeometry>& trap() const { return trap_; }
  void set_trap(const TrapGeometry& t) { trap_ = t; }

  // Static geometry, declared by the effects that own it (trap, walls).
  void add_static(const StaticShape& s);
  const std::vector<StaticShape>& statics() const { return statics_; }

  // Rod i's centre of mass without periodic wrapping (internal units).
  Vec2d unwrapped_position(int i) const;

  // A sequential stream for set-up work (placement), seeded from the run seed.
  Rng make_rng(const std::string& name) const { return Rng(Rng::stream_seed(scene_.seed, name)); }
  // The key of an effect's per-rod, per-step stream (keyed_rng.h).
  uint64_t rng_key(const std::string& name) const {
    return KeyedRng::stream_key(scene_.seed, name);
  }

  // Every touching contact point at the exact current poses
  // (observables/contact_overlap.h measures them).
  std::vector<ContactPoint> contacts() const { return engine_->contacts(); }

  const Engine& engine() const { return *engine_; }
  Engine& engine_for_setup() { return *engine_; }  // placement only: before the first step

  const std::vector<std::unique_ptr<Effect>>& effects() const { return effects_; }
  std::vector<std::string> effect_names() const;
  std::vector<std::string> observer_names() const;

  // The state a checkpoint holds (observables/checkpoint.cpp).
  void save_state(CheckpointOut& out) const;
  // Writes a checkpoint now and, as after every checkpoint, rebuilds the
  // engine from it, so that a run resumed from it continues exactly.
  void checkpoint(const std::string& path);
  // Sets every rod's centre (internal units; folded into a periodic box,
  // refused outside a walled one) and angle, between steps; the engine is
  // rebuilt from the new poses. Throws SceneError naming what is wrong.
  void set_poses(const std::vector<Vec2d>& position, const std::vector<double>& angle);

 private:
  // Before any work: every output can be written, none is an input
  // (output_path.h).
  void check_outputs() const;
  // Checkpoints are Sim's own (observables/checkpoint.h): the whole state,
  // on this trigger, and the engine rebuilt from it so that a resumed run
  // continues exactly.
  bool checkpointing() const { return !scene_.output.checkpoint.empty(); }
  Trigger checkpoint_trigger_;
  void build_species();
  EngineDef engine_def() const;
  void load_state(CheckpointIn& in);
  // An engine with the static geometry and no rods.
  void new_engine();
  // A new engine made from the rods' state alone (after a checkpoint).
  void rebuild_engine();

  Scene scene_;
  std::unique_ptr<Engine> engine_;
  Integrator integrator_;
  std::vector<Species> species_;
  Rods rods_;
  std::unique_ptr<Box> box_;
  std::optional<TrapGeometry> trap_;
  std::vector<StaticShape> statics_;
  std::vector<std::unique_ptr<Effect>> effects_;
  std::vector<Effect*> before_;
  std::vector<Effect*> after_;
  std::vector<std::unique_ptr<Observer>> observers_;
  Recorder* recorder_ = nullptr;
  double time_ = 0.0;
  long steps_ = 0;
  long first_step_ = 0;
  long engine_steps_ = 0;
  int largest_split_ = 1;
};

}  // namespace abrods
