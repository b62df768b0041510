// bench-proxy-moves: how often Box2D's broad phase must move a rod, and how
// many pairs it tracks. After --bench.warmup seconds, for --bench.measure
// seconds, counts per rod-step the proxy moves (a rod whose fat AABB in the
// tree changed: Box2D re-inserted it and queried the tree for new pairs) and
// the contacts (pairs of overlapping fat AABBs) and touching contacts.
// Prints one CSV row with a header.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <unordered_map>
#include <vector>

#include "bench_args.h"
#include "sim.h"

namespace {

// Box2D keeps a fixture's tree proxy id to itself; the tree hands it out to a
// query, with the fixture in the proxy's user data. Maps fixture -> fat AABB.
struct FatBoxes {
  const b2BroadPhase* bp;
  std::unordered_map<const b2Fixture*, b2AABB> fat;
  bool QueryCallback(int32 id) {
    const auto* fp = static_cast<const b2FixtureProxy*>(bp->GetUserData(id));
    fat[fp->fixture] = bp->GetFatAABB(id);
    return true;
  }
  void collect() {
    fat.clear();
    b2AABB all;
    all.lowerBound.Set(-1e9f, -1e9f);
    all.upperBound.Set(1e9f, 1e9f);
    bp->Query(this, all);
  }
};

bool same(const b2AABB& a, const b2AABB& b) {
  return a.lowerBound.x == b.lowerBound.x && a.lowerBound.y == b.lowerBound.y &&
         a.upperBound.x == b.upperBound.x && a.upperBound.y == b.upperBound.y;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const auto args = abrods::bench::parse_args(argc, argv);
    abrods::Sim sim(args.scene);
    sim.run_for(args.num("warmup", 1.0));
    const long steps = std::lround(args.num("measure", 1.0) / sim.dt());
    FatBoxes boxes{&sim.world().GetContactManager().m_broadPhase, {}};
    auto fat = [&](size_t i) { return boxes.fat.at(sim.rods()[i].body->GetFixtureList()); };
    boxes.collect();
    std::vector<b2AABB> last(sim.rods().size());
    for (size_t i = 0; i < last.size(); ++i) last[i] = fat(i);
    double moves = 0, contacts = 0, touching = 0;
    for (long k = 0; k < steps; ++k) {
      sim.step();
      boxes.collect();
      for (size_t i = 0; i < last.size(); ++i) {
        const b2AABB a = fat(i);
        // A rod that wrapped across the periodic box has a new body: counted as a move.
        if (!same(a, last[i])) ++moves;
        last[i] = a;
      }
      contacts += sim.world().GetContactCount();
      for (const b2Contact* c = sim.world().GetContactList(); c; c = c->GetNext())
        touching += c->IsTouching() ? 1 : 0;
    }
    const double rs = double(steps) * double(last.size());
    std::puts("rods,steps,proxy_moves_per_rod_step,contacts_per_rod,touching_per_rod");
    std::printf("%zu,%ld,%.4f,%.3f,%.3f\n", last.size(), steps, moves / rs, contacts / rs,
                touching / rs);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bench-proxy-moves: " << e.what() << "\n";
    return 2;
  }
}
