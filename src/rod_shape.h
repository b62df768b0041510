// The 2D outline of one rod: one or more convex pieces, in internal units,
// with the centroid at the origin and the pointed (leading) end toward +x.
#pragma once

#include <string>
#include <vector>

#include "vec2.h"

namespace abrods {

// The outlines, in the order of the shape key's choices (rt, a preset of
// stepped, comes after them).
enum class RodKind { kTapered, kBullet, kStepped, kRounded };

struct RodShapeDef {
  // "tapered": blunt end of full width narrowing linearly to tip_width (type-A
  // rods). "bullet": full width over the rear share `step_fraction`, then a
  // nose narrowing linearly to tip_width. "stepped": a thick part of full
  // width, then a thin part of tip_width, tapered in a single step (the
  // run-and-tumble rods). "rounded": the paper's simulated rod, a row of
  // overlapping discs shrinking linearly from the blunt end (diameter width)
  // to the tip (diameter tip_width), as the rounded taper that encloses them.
  RodKind kind = RodKind::kTapered;
  double length_cm = 0.45;
  double width_cm = 0.11;
  double tip_width_cm = 0.035;
  double step_fraction = 0.5;  // stepped only: the thick part's share of the length
};

RodShapeDef rt_rod_shape();  // R&T: 3.5 mm, 1.1 mm thick end, one step

struct RodShape {
  std::vector<std::vector<Vec2d>> pieces;  // convex, counter-clockwise
  double rounding = 0.0;  // every piece is its polygon widened by this radius (internal units)
  double area = 0.0;      // internal units^2
  double length = 0.0;
  double width = 0.0;
  double min_width = 0.0;
  double radius = 0.0;  // largest distance of any point of the outline from the centroid
};

// Throws SceneError naming `flag_prefix` keys when out of range.
RodShape make_rod_shape(const RodShapeDef& def, const std::string& flag_prefix);

}  // namespace abrods
