// A walled square of side box.side with its corner at the origin: four slabs
// 2 mm thick just outside it, overlapping at the corners.
#include "box/rectangle.h"
#include "scene.h"

namespace abrods {
namespace {

class SquareBox : public RectangleBox {
 public:
  using RectangleBox::RectangleBox;
  const char* type() const override { return "square"; }
  bool can_hold(Vec2d p, double r) const override {
    return p.x > r && p.x < l_ - r && p.y > r && p.y < l_ - r;
  }
  bool contains(Vec2d p) const override { return p.x >= 0 && p.x <= l_ && p.y >= 0 && p.y <= l_; }
  const char* walls_name() const override { return "square-wall"; }
  std::vector<StaticShape> walls() const override {
    const double t = 2.0;
    auto slab = [](double x0, double y0, double x1, double y1) {
      return StaticShape{Material::Wall, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, false};
    };
    return {slab(-t, -t, 0.0, l_ + t), slab(l_, -t, l_ + t, l_ + t), slab(-t, -t, l_ + t, 0.0),
            slab(-t, l_, l_ + t, l_ + t)};
  }
};

}  // namespace

std::unique_ptr<Box> make_square_box(const BoxDef& def) {
  return std::make_unique<SquareBox>(units::to_internal(def.side));
}

}  // namespace abrods
