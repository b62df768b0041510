// Static bodies as effects declare them: outlines in internal units, with the
// material that sets their friction and restitution. The engine builds them;
// rendering and the LAMMPS export draw them from the same list.
#pragma once

#include <cstdint>
#include <vector>

#include "vec2.h"

namespace abrods {

enum class Material : uint8_t { Rod = 0, Trap = 1, Wall = 2 };

struct StaticShape {
  Material material = Material::Wall;
  // A convex polygon, counter-clockwise; or, with `loop`, a closed chain that
  // collides on one side only, toward the left of each edge when walked in
  // the given order (counter-clockwise around the inside of a cell).
  std::vector<Vec2d> points;
  bool loop = false;
};

}  // namespace abrods
