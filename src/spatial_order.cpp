// Box2D v3 keeps its bodies in arrays in order of creation and walks them,
// and the contacts between them, every step. Bodies created in random order
// sit in random places in those arrays, so beyond a few thousand rods each
// walk misses the cache at almost every rod. Recreated in Z-order of their
// positions, neighbours in space are neighbours in memory. The order decays
// as rods move, by about a rod length per second (v = 0.34 cm/s).
#include "spatial_order.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include "sim.h"

namespace abrods {
namespace {

// Interleaves the low 16 bits of x and y: the Z-order (Morton) key.
uint32_t morton(uint32_t x, uint32_t y) {
  auto spread = [](uint32_t v) {
    v &= 0xffffu;
    v = (v | (v << 8)) & 0x00ff00ffu;
    v = (v | (v << 4)) & 0x0f0f0f0fu;
    v = (v | (v << 2)) & 0x33333333u;
    v = (v | (v << 1)) & 0x55555555u;
    return v;
  };
  return spread(x) | (spread(y) << 1);
}

}  // namespace

void order_rods_spatially(Sim& sim) {
  Rods& rods = sim.rods();
  sim.engine().read(rods);
  if (rods.size() < 2) return;
  // Cells of about a rod length: rods within a cell are within reach.
  double cell = 0.0;
  for (const auto& s : sim.species()) cell = std::max(cell, 2.0 * s.shape.radius);
  Vec2d lo{1e300, 1e300};
  for (const Vec2d& p : rods.position) lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
  std::vector<uint32_t> key(rods.size());
  for (size_t i = 0; i < rods.size(); ++i)
    key[i] = morton(uint32_t((rods.position[i].x - lo.x) / cell),
                    uint32_t((rods.position[i].y - lo.y) / cell));
  std::vector<int> order(rods.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return key[size_t(a)] < key[size_t(b)]; });
  sim.engine_for_setup().recreate_rods(order);
}

}  // namespace abrods
