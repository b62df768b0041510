// Overlap depths of all touching contacts, sorted (internal units, mm).
#pragma once

#include <vector>

#include "sim.h"

namespace abrods::testing {

inline std::vector<double> overlap_depths(const Sim& sim) { return sim.overlap_depths(); }

}  // namespace abrods::testing
