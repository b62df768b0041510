#include <sstream>
#include <string>

#include "box/box.h"
#include "keys/catalog.h"
#include "scene.h"

namespace abrods {
namespace {

using Factory = std::unique_ptr<Box> (*)(const BoxDef&);
// The one place that lists the kinds of box, in BoxKind's order.
const struct {
  const char* name;
  Factory make;
} kKinds[] = {
    {"periodic", make_periodic_box}, {"square", make_square_box}, {"circle", make_circular_cell}};

}  // namespace

std::unique_ptr<Box> make_box(const BoxDef& def) { return kKinds[int(def.type)].make(def); }

KeyGroup box_keys() {
  std::vector<std::string> kinds;
  for (const auto& k : kKinds) kinds.emplace_back(k.name);
  KeyGroup g("Box", "box/registry.cpp");
  g.keys = {
      Key::choice("box.type", kinds, "periodic",
                  "periodic; square (walled); circle (walled, optionally scalloped)")
          .to(&Scene::box, &BoxDef::type),
      Key::number("box.side", "cm", "8.685", "periodic or square box side (19.3 rod lengths)")
          .range(0.2, 1000)
          .to(&Scene::box, &BoxDef::side),
      Key::number("box.diameter", "cm", "13", "circle: cell diameter")
          .range(0.2, 1000)
          .to(&Scene::box, &BoxDef::diameter),
      Key::integer("box.scallops", "", "0", "circle: number of scallops in the rim")
          .range(0, 2000)
          .note("0 = smooth; else at least 6")
          .to(&Scene::box, &BoxDef::scallops),
      Key::number("box.scallop-depth", "cm", "0.3",
                  "circle: depth of each scallop, below diameter/4")
          .above(0.0)
          .to(&Scene::box, &BoxDef::scallop_depth),
  };
  g.check = [](const Scene& sc) {
    const BoxDef& b = sc.box;
    if (b.scallops > 0 && b.scallops < 6)
      scene_fail("--box.scallops = " + std::to_string(b.scallops) +
                 " is out of range: 0, or 6 to 2000");
    if (b.scallop_depth >= 0.25 * b.diameter) {
      std::ostringstream os;
      os << "--box.scallop-depth = " << b.scallop_depth
         << " is out of range: 0 < depth < diameter/4 = " << 0.25 * b.diameter << " cm";
      scene_fail(os.str());
    }
  };
  return g;
}

}  // namespace abrods
