// The box the rods live in: one type with the operations everyone asks of it,
// one file per kind (periodic.cpp, square.cpp, circular_cell.cpp). A new kind
// of box is one more file and one line in registry.cpp; nothing else compares
// box names. Internal units (mm).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "random.h"
#include "static_geometry.h"
#include "vec2.h"

namespace abrods {

struct BoxDef;

class Box {
 public:
  virtual ~Box() = default;
  virtual const char* type() const = 0;  // the box.type key's value
  virtual bool periodic() const { return false; }
  virtual double area() const = 0;
  // The axis-aligned rectangle the box spans (its periodic cell, or the
  // square or circle's bounding square): lower corner and sides.
  virtual Vec2d lo() const = 0;
  virtual Vec2d size() const = 0;
  Vec2d center() const { return lo() + 0.5 * size(); }
  // May a rod whose outline reaches `reach` from its centre start at p?
  virtual bool can_hold(Vec2d p, double reach) const = 0;
  // Is p inside (for rods given one by one)? A periodic box folds p in.
  virtual bool contains(Vec2d p) const = 0;
  virtual Vec2d uniform_point(Rng& rng) const = 0;
  // How far from the centre a trap may reach along and across its axis;
  // returns why a trap of that size does not fit, or "".
  virtual std::string misfit(double depth, double span, double thickness) const = 0;
  // The walls this box is made of (none for a periodic box), and the name of
  // the effect that builds them.
  virtual std::vector<StaticShape> walls() const { return {}; }
  virtual const char* walls_name() const { return nullptr; }
  // The boundary to draw, closed, counter-clockwise.
  virtual std::vector<Vec2d> outline() const = 0;
};

// Throws SceneError naming the key when the definition is not a box.
std::unique_ptr<Box> make_box(const BoxDef& def);

// The kinds, each in its own file.
std::unique_ptr<Box> make_periodic_box(const BoxDef& def);
std::unique_ptr<Box> make_square_box(const BoxDef& def);
std::unique_ptr<Box> make_circular_cell(const BoxDef& def);

}  // namespace abrods
