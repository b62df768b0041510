// Shared pieces of the subcommands: Params from flags, and the solver options.
#pragma once

#include "area_integrator.h"
#include "cli.h"
#include "params.h"

namespace abrods::theory {

// Physical parameters from the flags; --arm defaults to 10 ell.
Params params_from(const Args& a);

SolverOptions solver_from(const Args& a);

// --theta (degrees) in radians.
double theta_from(const Args& a);

}  // namespace abrods::theory
