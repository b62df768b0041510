// The plug's membership without the rest-speed flicker (output.plug-exchange
// = true), per species:
//   held_S     rods in the trap that have come to rest in it since they last
//              entered it: a held rod stays held while its centre is in the
//              triangle, whatever its speed, and is let go only by leaving;
//   arrived_S  rods that became held since the last sample (came in from
//              outside, or were moving in the trap, and came to rest);
//   escaped_S  held rods whose centre left the triangle since the last sample.
// So held_S(t) - held_S(t - dt) = arrived_S - escaped_S exactly, and
// n_rest_S <= held_S <= n_trap_S. These are the theory's two fluxes apart,
// influx onto the plug and its expulsion: joined and released
// (output.trap-flux) count every rod whose speed crosses trap.rest-speed, and
// in a plug that flicker is tens of times the net rate. Counted from the
// states at the samples (rest is eta's: in the triangle and slower than
// trap.rest-speed over the interval), so sample-every sets the resolution.
// held starts at the first sample with the rods then at rest; arrived and
// escaped are -1 (not measured) there.
#pragma once

#include <memory>

#include "observables/observable.h"

namespace abrods {
std::unique_ptr<Observable> make_plug_exchange();
}
