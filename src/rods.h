// The rods as every effect and observable sees them: plain arrays indexed by
// the rod's permanent id (its place in the initial numbering), never by
// anything of the engine's. The engine writes the state after each step; drive
// and noise effects write what they want of the next step into `push`, and the
// integrator (integrator.h) turns that into the engine's terms.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "vec2.h"

namespace abrods {

// What the drive and noise effects ask of one rod for the coming step, in
// overdamped terms: a speed along its axis, a velocity, and a turn.
struct RodPush {
  double axial = 0.0;  // internal units/s along e = (cos a, sin a)
  Vec2d velocity;      // internal units/s
  double turn = 0.0;   // rad over the step
};

struct Rods {
  // State after the last step (internal units, radians, seconds).
  std::vector<Vec2d> position;  // centre of mass; in [0, L) in a periodic box
  std::vector<double> angle;    // continuous: never wrapped, so turns add up
  std::vector<Vec2d> velocity;
  std::vector<double> omega;
  std::vector<int> species;
  std::vector<std::array<int, 2>> image;  // box lengths crossed: unwrapped = position + image L

  std::vector<RodPush> push;  // this step's requests, cleared before the drive

  size_t size() const { return position.size(); }
  Vec2d axis(size_t i) const { return {std::cos(angle[i]), std::sin(angle[i])}; }
  void resize(size_t n) {
    position.resize(n);
    angle.resize(n);
    velocity.resize(n);
    omega.resize(n);
    species.resize(n);
    image.resize(n);
    push.resize(n);
  }
};

}  // namespace abrods
