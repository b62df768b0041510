#include "closed_form.h"

#include <cmath>

namespace abrods::theory {

double capture_escape_ratio(const Params& p) { return p.phi * p.v * p.v * p.tau / p.deff; }

double theta_c(const Params& p) { return std::pow(capture_escape_ratio(p), 1.0 / (1.0 + p.alpha)); }

double phi_c_mips(const Params& p) { return p.w / (p.v * p.tau); }

double capture_width(const Params& p) { return p.v * p.tau; }

double trap_area(double arm, double theta) {
  // sin(pi) evaluates to 1.2e-16, not 0: a flat "trap" must have exactly no area.
  if (theta >= kPi) return 0.0;
  return 0.5 * arm * arm * std::sin(theta);
}

double influx_term(const Params& p, double theta) { return p.phi * p.v * p.v * p.tau / theta; }

double escape_term(const Params& p, double theta) { return p.deff * std::pow(theta, p.alpha); }

}  // namespace abrods::theory
