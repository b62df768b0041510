// Rods crossing into and out of the trap, and joining and leaving its plug,
// between two samples (output.trap-flux = true), per species:
//   entered_S, left_S    rods whose centre came into / went out of the trap
//                        triangle since the last sample;
//   joined_S, released_S rods that became / stopped being at rest in it (eta's
//                        N0: over an interval, dN0 = joined - released).
// The plug's growth is the balance of the two fluxes the theory names
// (dr/dt = influx - expulsion); their rates against the plug's size test each
// term apart. Counted from the states at the two samples, so a rod that
// crosses and crosses back between them counts in neither: sample-every sets
// the resolution. A change needs the state at an earlier sample, so joined and released
// are -1 (not measured) at a run's first sample. A plug rod whose speed
// flickers about the rest speed counts in joined and released again and
// again: output.plug-exchange counts each rod's visit to the plug once.
#pragma once

#include <memory>

#include "observables/observable.h"

namespace abrods {
class Sim;
std::unique_ptr<Observable> make_trap_flux(const Sim&);
}  // namespace abrods
