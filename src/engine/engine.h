// The contact engine behind a narrow interface: Box2D v3.1 and its world, ids
// and callbacks live in engine/*.cpp only. The engine owns the rods' bodies,
// the static geometry, the periodic images and the worker threads; it takes
// velocities, impulses and poses from the integrator and writes the state
// after each step back into Rods.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rod_shape.h"
#include "rods.h"
#include "static_geometry.h"

namespace abrods {

struct EngineDef {
  double dt = 0.02;              // s
  int substeps = 24;             // soft-step substeps per step
  int part_substeps = 8;         // fewest substeps of each part of a split step
  double contact_hertz = 200.0;  // contact stiffness (Hz); Box2D caps it at 0.125 substeps / dt
  double damping_ratio = 10.0;   // contact damping ratio
  double push_speed = 20.0;      // internal units/s: fastest overlap recovery
  double length_units = 10.0;    // b2SetLengthUnitsPerMeter: tolerances per internal unit
  int threads = 1;
  bool continuous = false;  // time of impact against static bodies
  bool rods_collide = true;
  double momentum_time = 0.0;  // s; > 0: inertial, rods get linear and angular damping 1/tau_m
  double restitution_threshold = 1.0;  // internal units/s
  // Friction and restitution of a rod against a rod, the trap, a wall.
  double friction[3] = {0.05, 0.03, 0.03};
  double restitution[3] = {0.3, 0.65, 0.65};
  double max_speed = 0.0;  // internal units/s: the fastest a rod is driven (periodic margin)
  bool periodic = false;
  double lx = 0.0, ly = 0.0;  // periodic box sides, internal units
};

// One touching pair at the exact current poses (periodic images resolved).
struct ContactPoint {
  double depth = 0.0;  // overlap, internal units, >= 0
  bool rod_rod = true;
  int a = -1, b = -1;          // rods (b = -1 against static geometry)
  bool through_image = false;  // the pair meets across a periodic seam
};

class Engine {
 public:
  explicit Engine(const EngineDef& def);
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  void add_static(const StaticShape& s);
  // Creates rod `id`'s body (ids are 0, 1, 2, ... in order of creation).
  void add_rod(const RodShape& shape, Vec2d position, double angle);
  // Would a rod of this shape at (position, angle) overlap static geometry
  // (and, with rods_too, a rod other than `self`)? Periodic images are tested too.
  bool overlaps(const RodShape& shape, Vec2d position, double angle, bool rods_too,
                int self = -1) const;
  // Recreates every rod's body in the given order, so that bodies close in
  // space are close in the engine's memory; rod ids stay as they are.
  void recreate_rods(const std::vector<int>& order);
  // A rod's velocities and image counters as they were (rebuilding a world
  // from a checkpoint), before any step.
  void restore(int rod, Vec2d velocity, double omega, std::array<int, 2> image);
  // Reads the state of every rod into `rods` (also sizes it).
  void read(Rods& rods) const;

  // Before the integrator, each step: periodic images made and synchronised.
  void begin_step();
  // What the integrator sets before a step (for a rod and all its images).
  void set_velocity(int rod, Vec2d v, double omega);
  void apply_impulse(int rod, Vec2d j, double angular);
  void set_angle(int rod, double angle);  // a turn applied directly, not through the solver
  double mass(int rod) const;
  double inertia(int rod) const;

  // One step of dt: Box2D's soft step, periodic wraps, state into `rods`.
  // With split k > 1, a part of one: a Box2D step of dt/k with
  // substeps_per_part(k) substeps.
  void step(Rods& rods, int split = 1);
  // ceil(substeps/k), the same solver work per dt, but never fewer than
  // min(substeps, part_substeps): a jammed plug in Box2D steps of few
  // substeps compresses beyond the overlap target although the substep is
  // as short (docs/model.md, "Fast-turning rods").
  int substeps_per_part(int split) const;

  // Every touching contact point at the exact current poses.
  std::vector<ContactPoint> contacts() const;
  // Periodic image bodies that exist now (0 in a walled box: none are made).
  size_t image_bodies() const;

  const EngineDef& def() const { return def_; }
  static std::string version();  // "Box2D 3.1.1 (SSE2)"

  struct Impl;  // engine/box2d_internal.h

 private:
  EngineDef def_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace abrods
