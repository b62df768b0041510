#include "command_params.h"

#include "steppers.h"

namespace abrods::theory {

Params params_from(const Args& a) {
  Params p;
  auto take = [&a](const char* name, double& field) {
    auto it = a.num.find(name);
    if (it != a.num.end()) field = it->second;
  };
  take("phi", p.phi);
  take("v", p.v);
  take("tau", p.tau);
  take("deff", p.deff);
  take("alpha", p.alpha);
  take("w", p.w);
  take("ell", p.ell);
  p.arm = 10.0 * p.ell;
  take("arm", p.arm);
  take("supply", p.supply);
  return p;
}

SolverOptions solver_from(const Args& a) {
  SolverOptions o;
  o.stepper = a.get_str("stepper");
  if (!stepper_by_name(o.stepper))
    throw UsageError("--stepper: '" + o.stepper +
                     "' is not a GSL stepper; valid: rk2 rk4 rkf45 rkck rk8pd rk1imp rk2imp "
                     "rk4imp bsimp msadams msbdf");
  o.rel_tol = a.get("tol");
  return o;
}

double theta_from(const Args& a) { return deg_to_rad(a.get("theta")); }

}  // namespace abrods::theory
