#include <string>

#include "box/box.h"
#include "scene.h"

namespace abrods {

std::unique_ptr<Box> make_box(const BoxDef& def) {
  using Factory = std::unique_ptr<Box> (*)(const BoxDef&);
  // The one place that lists the kinds of box.
  static const struct {
    const char* name;
    Factory make;
  } kKinds[] = {
      {"periodic", make_periodic_box}, {"square", make_square_box}, {"circle", make_circular_cell}};
  std::string names;
  for (const auto& k : kKinds) {
    if (def.type == k.name) return k.make(def);
    names += names.empty() ? k.name : std::string(", ") + k.name;
  }
  throw SceneError("--box.type = " + def.type + " is not a box: use " + names);
}

}  // namespace abrods
