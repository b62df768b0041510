// Trapping efficiency eta = N0 a / A_t (the paper's definition): N0 the rods
// whose centre is in the trap triangle and whose speed, measured as the
// displacement over the last sampling interval, is below trap.rest-speed; a
// the area of one rod (summed over species in a mixture); A_t = L^2 sin(theta)/2.
// Also the rods in the trap region and the rods at rest there, per species.
#pragma once

#include <memory>

#include "observables/observable.h"

namespace abrods {
std::unique_ptr<Observable> make_trap_efficiency();
}
