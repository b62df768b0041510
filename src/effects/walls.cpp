// Hard walls of a closed box: a square of side `box.side` with its corner at
// the origin, or the experiment's circular cell of diameter `box.diameter`
// centred at the origin. The cell's rim may be scalloped: `box.scallops`
// arcs r(phi) = R - d (1 - |sin(n phi / 2)|), cusps pointing inward, which stop
// rods from gathering along a smooth wall, as in the experiment.
#include <algorithm>
#include <cmath>
#include <vector>

#include "effect.h"
#include "effects/registry.h"
#include "sim.h"
#include "units.h"

namespace abrods {
namespace {

class Walls : public Effect {
 public:
  explicit Walls(const BoxDef& d) : def_(d) {}
  const char* name() const override {
    return def_.type == "circle" ? "circular-wall" : "square-wall";
  }
  int stage() const override { return kGeometry; }

  void setup(Sim& sim) override {
    if (def_.type == "square") {
      // Four slabs 2 mm thick outside [0, L]^2, overlapping at the corners.
      const double l = sim.box().lx, t = 2.0;
      auto slab = [&](double x0, double y0, double x1, double y1) {
        sim.add_static({Material::Wall, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, false});
      };
      slab(-t, -t, 0.0, l + t);
      slab(l, -t, l + t, l + t);
      slab(-t, -t, l + t, 0.0);
      slab(-t, l, l + t, l + t);
      return;
    }
    const double r = sim.box().radius;
    const double d = units::to_internal(def_.scallop_depth);
    const int n = def_.scallops;
    const int pts = n > 0 ? 16 * n : std::max(64, int(2.0 * units::kPi * r / 1.0));
    StaticShape rim{Material::Wall, {}, true};
    for (int k = 0; k < pts; ++k) {
      const double ph = 2.0 * units::kPi * k / pts;
      const double rr = n > 0 ? r - d * (1.0 - std::fabs(std::sin(0.5 * n * ph))) : r;
      rim.points.push_back({rr * std::cos(ph), rr * std::sin(ph)});
    }
    sim.add_static(rim);  // counter-clockwise: it collides on the inside
  }

 private:
  BoxDef def_;
};

}  // namespace

std::unique_ptr<Effect> make_walls(const Scene& sc) {
  if (sc.box.type == "periodic") return nullptr;
  return std::make_unique<Walls>(sc.box);
}

}  // namespace abrods
