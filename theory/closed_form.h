// Closed-form results of the continuum theory (docs/theory.md).
#pragma once

#include "params.h"

namespace abrods::theory {

// phi v^2 tau / D_eff: the dimensionless ratio of capture to escape.
double capture_escape_ratio(const Params& p);

// theta_c = (phi v^2 tau / D_eff)^(1/(1+alpha)), radians.
double theta_c(const Params& p);

// Bulk motility-induced phase separation threshold phi_c = w / (v tau).
double phi_c_mips(const Params& p);

// Width of the capture zone, v tau (cm).
double capture_width(const Params& p);

// Trap area A_t = L^2 sin(theta) / 2 (cm^2), theta in radians.
double trap_area(double arm, double theta);

// Influx and escape terms of r dr/dt (cm^2/s): phi v^2 tau / theta and D_eff theta^alpha.
double influx_term(const Params& p, double theta);
double escape_term(const Params& p, double theta);

}  // namespace abrods::theory
