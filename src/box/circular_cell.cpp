// The experiment's circular cell, diameter box.diameter, centred at the
// origin. Its rim may be scalloped: box.scallops arcs
// r(phi) = R - d (1 - |sin(n phi / 2)|), cusps pointing inward, which stop
// rods from gathering along a smooth wall, as in the experiment.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "box/box.h"
#include "scene.h"
#include "units.h"

namespace abrods {
namespace {

class CircularCell : public Box {
 public:
  CircularCell(double radius, int scallops, double depth) : r_(radius), n_(scallops), d_(depth) {}
  const char* type() const override { return "circle"; }
  double area() const override { return units::kPi * r_ * r_; }
  Vec2d lo() const override { return {-r_, -r_}; }
  Vec2d size() const override { return {2 * r_, 2 * r_}; }
  bool can_hold(Vec2d p, double reach) const override {
    // Inside the rim itself, not only the circle through the scallops' crests:
    // between two cusps a rod could otherwise start behind the wall, where no
    // edge of the rim crosses it and the overlap query cannot see it.
    return std::hypot(p.x, p.y) < rim(std::atan2(p.y, p.x)) - reach;
  }
  bool contains(Vec2d p) const override { return std::hypot(p.x, p.y) < r_; }
  Vec2d uniform_point(Rng& rng) const override {
    const double rr = r_ * std::sqrt(rng.uniform());
    const double ph = 2.0 * units::kPi * rng.uniform();
    return {rr * std::cos(ph), rr * std::sin(ph)};
  }
  std::string misfit(double depth, double span, double t) const override {
    const double reach = std::hypot(0.5 * depth + t, 0.5 * span);
    const double room = r_ - d_;
    if (reach < room) return "";
    std::ostringstream why;
    why << "it reaches " << units::to_cm(reach) << " cm from the centre, the cell only "
        << units::to_cm(room) << " cm";
    return why.str();
  }
  const char* walls_name() const override { return "circular-wall"; }
  std::vector<StaticShape> walls() const override {
    StaticShape s{Material::Wall, outline(), true};  // counter-clockwise: collides on the inside
    return {s};
  }
  std::vector<Vec2d> outline() const override {
    const int pts = n_ > 0 ? 16 * n_ : std::max(64, int(2.0 * units::kPi * r_ / 1.0));
    std::vector<Vec2d> v;
    for (int k = 0; k < pts; ++k) {
      const double ph = 2.0 * units::kPi * k / pts;
      v.push_back({rim(ph) * std::cos(ph), rim(ph) * std::sin(ph)});
    }
    return v;
  }

 private:
  double rim(double phi) const {
    return n_ > 0 ? r_ - d_ * (1.0 - std::fabs(std::sin(0.5 * n_ * phi))) : r_;
  }
  double r_;
  int n_;
  double d_;
};

}  // namespace

std::unique_ptr<Box> make_circular_cell(const BoxDef& def) {
  return std::make_unique<CircularCell>(units::to_internal(0.5 * def.diameter), def.scallops,
                                        units::to_internal(def.scallop_depth));
}

}  // namespace abrods
