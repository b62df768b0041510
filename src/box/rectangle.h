// What the periodic and the square box share: an L x L cell at the origin.
#pragma once

#include <sstream>

#include "box/box.h"
#include "units.h"

namespace abrods {

class RectangleBox : public Box {
 public:
  explicit RectangleBox(double side) : l_(side) {}
  double area() const override { return l_ * l_; }
  Vec2d lo() const override { return {0.0, 0.0}; }
  Vec2d size() const override { return {l_, l_}; }
  Vec2d uniform_point(Rng& rng) const override {
    const double x = rng.uniform() * l_;
    return {x, rng.uniform() * l_};
  }
  std::string misfit(double depth, double span, double) const override {
    if (span < l_ && depth < l_) return "";
    std::ostringstream why;
    why << "it spans " << units::to_cm(span) << " cm across and " << units::to_cm(depth)
        << " cm along its axis, the box side is " << units::to_cm(l_) << " cm";
    return why.str();
  }
  std::vector<Vec2d> outline() const override { return {{0, 0}, {l_, 0}, {l_, l_}, {0, l_}}; }

 protected:
  double l_;
};

}  // namespace abrods
