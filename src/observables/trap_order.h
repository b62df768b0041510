// Order of the rods whose centre is in the trap triangle, the paper's layered
// ("smectic") aggregate with a tilt wall down the bisector:
//   S        = |<exp(2 i a)>|, nematic order; its phase gives the director n;
//   smectic  = max over d in [0.8, 1.2] l of |<exp(2 pi i x_par / d)>|, with
//              x_par = (r - apex) . n the position along the layer normal
//              (taken parallel to n, as in a smectic A) and l the mean rod
//              length: the density modulation at a layer spacing near l;
//   tilt     = the angle between the directors of the rods on either side of
//              the bisector (the two arms' domains), in degrees, 0 to 90.
// With fewer than kMinRods rods in the trap S and smectic are 0; tilt is -1
// when either half holds fewer than kMinRods. The CSV never holds a NaN.
#pragma once

#include <memory>

#include "observables/observable.h"

namespace abrods {

struct TrapOrder {
  static constexpr int kMinRods = 3;
  int rods = 0;
  double nematic = 0.0;
  double smectic = 0.0;
  double spacing = 0.0;  // the d that maximised the smectic order, internal units (0 if none)
  double tilt_deg = -1.0;
};

TrapOrder measure_trap_order(const Sim& sim);
std::unique_ptr<Observable> make_trap_order();

}  // namespace abrods
