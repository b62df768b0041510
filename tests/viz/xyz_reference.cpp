// Runs a scene (the arguments after the first, as abrods takes them) and
// writes, beside whatever outputs the scene asks for, the final state read
// straight from the Sim: the values a third-party reader of those outputs
// must find. Usage: xyz_reference REFERENCE.txt [abrods flags...]
#include <cstdio>
#include <iostream>
#include <string>

#include "scene.h"
#include "sim.h"
#include "units.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: xyz_reference REFERENCE.txt [abrods flags...]\n";
    return 2;
  }
  const std::string reference = argv[1];
  try {
    argv[1] = argv[0];  // parse_scene skips its argv[0]
    const auto scene = abrods::parse_scene(argc - 1, argv + 1);
    if (!scene) return 2;
    abrods::Sim sim(*scene);
    sim.run_for(scene->duration);
    sim.finish();

    using abrods::units::to_cm;
    FILE* f = std::fopen(reference.c_str(), "w");
    if (!f) throw std::runtime_error(reference + ": cannot write");
    const auto& box = sim.box();
    std::fprintf(f, "box %s %.17g %.17g time %.17g rods %zu\n", box.type(), to_cm(box.size().x),
                 to_cm(box.size().y), sim.time(), sim.rods().size());
    const abrods::Rods& rods = sim.rods();
    for (size_t i = 0; i < rods.size(); ++i) {
      const abrods::Vec2d c = rods.position[i], v = rods.velocity[i];
      std::fprintf(f, "%s %.17g %.17g %.17g %.17g %.17g %d %d\n",
                   sim.species()[size_t(rods.species[i])].def.name.c_str(), to_cm(c.x), to_cm(c.y),
                   rods.angle[i], to_cm(v.x), to_cm(v.y), rods.image[i][0], rods.image[i][1]);
    }
    std::fclose(f);
  } catch (const std::exception& e) {
    std::cerr << "xyz_reference: " << e.what() << "\n";
    return 1;
  }
}
