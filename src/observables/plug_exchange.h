// The plug's membership without the rest-speed flicker (output.plug-exchange
// = true), per species:
//   held_S     rods in the trap that have come to rest in it since they last
//              entered it: a held rod stays held while its centre is in the
//              triangle, whatever its speed, and is let go only by leaving;
//   arrived_S  rods that became held since the last sample (came in from
//              outside, or were moving in the trap, and came to rest);
//   escaped_S  held rods whose centre left the triangle since the last sample.
// So held_S(t) - held_S(t - dt) = arrived_S - escaped_S exactly, and
// n_rest_S <= held_S <= n_trap_S. With output.plug-exchange-margin m > 0 a held
// rod is let go only when its centre lies farther than m outside the triangle
// (a held rod may then sit just outside it, and held_S may exceed n_trap_S):
// a rod poking out of the mouth and back is then no escape and no arrival,
// and at m of about a rod length that flicker is 40-60 % of the m = 0 count
// in a plug filled to the mouth (docs/experiments/plug-size.md). These are the theory's
// two fluxes apart, influx onto the plug and its expulsion: joined and released (output.trap-flux)
// count every rod whose speed crosses trap.rest-speed, and in a plug that flicker is tens of times
// the net rate. Counted from the states at the samples (rest is eta's: in the triangle and slower
// than trap.rest-speed over the interval), so sample-every sets the resolution. held starts at the
// first sample with the rods then at rest; arrived and escaped are -1 (not measured) there.
#pragma once

#include <memory>

#include "observables/observable.h"

namespace abrods {
class Sim;
std::unique_ptr<Observable> make_plug_exchange(const Sim& sim);
}  // namespace abrods
