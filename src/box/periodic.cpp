// The periodic box, side box.side: no walls; the engine makes the periodic
// images (engine/periodic_images.h). The seam belongs to the low side.
#include "box/rectangle.h"
#include "scene.h"

namespace abrods {
namespace {

class PeriodicBox : public RectangleBox {
 public:
  using RectangleBox::RectangleBox;
  const char* type() const override { return "periodic"; }
  bool periodic() const override { return true; }
  bool can_hold(Vec2d, double) const override { return true; }
  bool contains(Vec2d p) const override { return p.x >= 0 && p.x <= l_ && p.y >= 0 && p.y <= l_; }
};

}  // namespace

std::unique_ptr<Box> make_periodic_box(const BoxDef& def) {
  return std::make_unique<PeriodicBox>(units::to_internal(def.side));
}

}  // namespace abrods
