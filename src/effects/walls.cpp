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
    b2BodyDef bd;
    bd.type = b2_staticBody;
    b2Body* body = sim.world().CreateBody(&bd);
    b2FixtureDef fd;
    fd.userData.pointer = FixtureTag{Material::Wall, false, -1}.pack();
    if (def_.type == "square") {
      const float l = float(sim.box().lx), t = 2.0f;
      const b2Vec2 mids[4] = {{-0.5f * t, 0.5f * l},
                              {l + 0.5f * t, 0.5f * l},
                              {0.5f * l, -0.5f * t},
                              {0.5f * l, l + 0.5f * t}};
      for (int k = 0; k < 4; ++k) {
        b2PolygonShape wall;
        if (k < 2)
          wall.SetAsBox(0.5f * t, 0.5f * l + t, mids[k], 0.0f);
        else
          wall.SetAsBox(0.5f * l + t, 0.5f * t, mids[k], 0.0f);
        fd.shape = &wall;
        body->CreateFixture(&fd);
      }
      return;
    }
    const double r = sim.box().radius;
    const double d = units::to_internal(def_.scallop_depth);
    const int n = def_.scallops;
    const int pts = n > 0 ? 16 * n : std::max(64, int(2.0 * units::kPi * r / 1.0));
    std::vector<b2Vec2> v;
    for (int k = 0; k < pts; ++k) {
      const double ph = 2.0 * units::kPi * k / pts;
      const double rr = n > 0 ? r - d * (1.0 - std::fabs(std::sin(0.5 * n * ph))) : r;
      v.emplace_back(float(rr * std::cos(ph)), float(rr * std::sin(ph)));
    }
    // Box2D 2.4 chains collide on one side only, the right of each edge:
    // wound clockwise, that side faces the inside of the cell, where the rods are.
    std::reverse(v.begin(), v.end());
    b2ChainShape chain;
    chain.CreateLoop(v.data(), int(v.size()));
    fd.shape = &chain;
    body->CreateFixture(&fd);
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
