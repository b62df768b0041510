// Overlap depths of all touching contacts, sorted (internal units, mm).
#pragma once

#include <algorithm>
#include <vector>

#include "sim.h"

namespace abrods::testing {

inline std::vector<double> overlap_depths(Sim& sim) {
  std::vector<double> d;
  for (b2Contact* c = sim.world().GetContactList(); c; c = c->GetNext()) {
    if (!c->IsTouching()) continue;
    b2WorldManifold wm;
    c->GetWorldManifold(&wm);
    for (int i = 0; i < c->GetManifold()->pointCount; ++i)
      d.push_back(std::max(0.0, -double(wm.separations[i])));
  }
  std::sort(d.begin(), d.end());
  return d;
}

}  // namespace abrods::testing
