// Box2D walks its body list and contact graph every step (island building in
// b2World::Solve, b2ContactManager::Collide), and the broad phase touches a
// rod's neighbours through tree nodes. Bodies placed in random order sit in
// random places in memory, so beyond a few thousand rods each of those walks
// misses the cache at almost every rod (perf: Solve and Collide doubled their
// share from 10^3 to 10^4 rods). Recreated in Z-order of their positions the
// bodies, fixtures and shapes come out of Box2D's block allocator in address
// order along the curve, and the body list is in spatial order.
//
// Rods then renumber along the curve. This changes which rod draws which
// random number, not the physics: positions, orientations and species are
// kept exactly. The order decays as rods move, by about a rod length per
// second (v = 0.34 cm/s); a cluster of rods that stays together stays local.
#include "spatial_order.h"

#include <algorithm>
#include <cstdint>
#include <functional>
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
  auto& rods = sim.rods();
  if (rods.size() < 2) return;
  struct Saved {
    uint32_t key;
    int species;
    b2Vec2 pos;
    float angle;
  };
  // Cells of about a rod length: rods within a cell are within reach.
  double cell = 0.0;
  for (const auto& s : sim.species()) cell = std::max(cell, 2.0 * s.shape.radius);
  b2Vec2 lo(1e30f, 1e30f);
  for (const auto& r : rods) lo = b2Min(lo, r.body->GetPosition());
  std::vector<Saved> saved;
  saved.reserve(rods.size());
  for (const auto& r : rods) {
    const b2Vec2 p = r.body->GetPosition();
    saved.push_back({morton(uint32_t((p.x - lo.x) / cell), uint32_t((p.y - lo.y) / cell)),
                     r.species, p, r.body->GetAngle()});
  }
  // Freed in descending address order, Box2D's free lists hand the memory
  // back in ascending order, so the new bodies lie along the curve.
  std::vector<b2Body*> old;
  old.reserve(rods.size());
  for (const auto& r : rods) old.push_back(r.body);
  std::sort(old.begin(), old.end(), std::greater<b2Body*>());
  for (b2Body* b : old) sim.world().DestroyBody(b);
  std::stable_sort(saved.begin(), saved.end(),
                   [](const Saved& a, const Saved& b) { return a.key < b.key; });
  for (size_t k = 0; k < saved.size(); ++k) {
    rods[k].species = saved[k].species;
    rods[k].image = {0, 0};
    rods[k].body = sim.create_rod_body(saved[k].species, saved[k].pos, saved[k].angle,
                                       FixtureTag{Material::Rod, false, int(k)});
  }
}

}  // namespace abrods
