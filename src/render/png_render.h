// One picture of the simulation state, drawn with Cairo into a PNG: the box,
// every static body (trap arms, walls) from the Box2D world itself, the trap
// region, every rod with its real outline (all convex pieces of its shape),
// coloured by species or by orientation, a scale bar and the time.
#pragma once

#include <string>

namespace abrods {

class Sim;

struct PngStyle {
  int width = 800;                    // pixels; the height follows the box's aspect
  bool color_by_orientation = false;  // false: by species
};

// Writes `path` atomically (see atomic_file.h); throws std::runtime_error
// naming the path when it cannot.
void render_png(const Sim& sim, const PngStyle& style, const std::string& path);

}  // namespace abrods
