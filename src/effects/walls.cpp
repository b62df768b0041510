// Hard walls of a closed box: the walls the box is made of (src/box/), built
// as static geometry; a periodic box has none and makes no such effect.
#include "box/box.h"
#include "effect.h"
#include "sim.h"
#include "style.h"

namespace abrods {
namespace {

class Walls : public Effect {
 public:
  explicit Walls(std::unique_ptr<Box> box) : name_(box->walls_name()) {}
  const char* name() const override { return name_; }
  int stage() const override { return kGeometry; }
  bool to_lammps(LammpsDeck&) const override { return true; }  // they become frozen beads
  void setup(Sim& sim) override {
    for (const StaticShape& s : sim.box().walls()) sim.add_static(s);
  }

 private:
  const char* name_;  // a string literal of the box's
};

}  // namespace

std::unique_ptr<Effect> make_walls(const Scene& sc) {
  auto box = make_box(sc.box);
  if (!box->walls_name()) return nullptr;
  return std::make_unique<Walls>(std::move(box));
}

ABRODS_STYLE(walls, Style{Style::Kind::kEffect, "walls", 6.5, {}, {}, make_walls, {}})

}  // namespace abrods
