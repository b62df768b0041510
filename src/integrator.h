// The one place that knows the dynamics mode. Drive and noise effects say
// what they want of each rod for the coming step (Rods::push, in overdamped
// terms: an axial speed u, a velocity w, a turn da); the integrator turns it
// into what the engine is given.
//
// Overdamped (default): the rod's velocity is set to u e + w and its angular
// velocity to da / dt; the contact solver then removes what contacts forbid,
// so contact forces act within the step and leave no momentum behind (the
// overdamped limit of hard, frictional rods). A turn larger than pi/4 in one
// step (a tumble, a kick) is applied to the orientation directly, unless the
// turned rod would overlap the trap, a wall or another rod: they block such a
// turn as the solver blocks a small one.
//
// Inertial (`dynamics = inertial`): rods carry momentum with linear and
// angular damping gamma = 1 / tau_m; the request becomes the impulse
// m gamma dt (u e + w) and the angular impulse I gamma da, so that a free rod
// relaxes to speed u and a turn da is completed once the damping has acted.
//
// Fast-turning rods (`engine.turn-sweep`): Box2D finds a step's contact
// points at its start, so a rod whose outline sweeps further than the
// speculative distance by turning can pass into a neighbour it was not yet
// near. With a sweep limit s, a step whose largest solver turn sweeps
// |da| r > s (r the rod's reach) is run as k = ceil(|da| r / s) parts of
// dt/k, each given the same request: the same angular velocity da / dt and
// the axial speed along the rod's axis at the start of the step (overdamped),
// or 1/k of the impulses along it (inertial). The noise is drawn once per step: an overdamped rod
// that touches nothing turns by exactly da either way, and an inertial one
// receives the same impulse spread over the step. Rods
// that touch nothing (rods-collide false, no trap, no walls) are never split.
#pragma once

#include "rods.h"

namespace abrods {

class Engine;
class Sim;

class Integrator {
 public:
  Integrator(bool inertial, double momentum_time, double dt)
      : inertial_(inertial), gamma_(inertial ? 1.0 / momentum_time : 0.0), dt_(dt) {}
  bool inertial() const { return inertial_; }
  // Into how many parts this step is run (1 unless a turn-sweep limit is set
  // and exceeded).
  int split(const Sim& sim, const Rods& rods) const;
  // Hands this step's requests to the engine, for part `part` of `split`.
  void apply(const Sim& sim, const Rods& rods, Engine& engine, int part = 0, int split = 1);

 private:
  std::vector<Vec2d> start_axis_;  // each rod's axis at the start of a split step
  bool inertial_;
  double gamma_;
  double dt_;
};

}  // namespace abrods
