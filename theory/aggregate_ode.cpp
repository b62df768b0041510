#include "aggregate_ode.h"

#include <cmath>
#include <limits>

#include "closed_form.h"

namespace abrods::theory {

double area_rate(const Params& p, double theta) {
  return 2.0 * (influx_term(p, theta) - escape_term(p, theta));
}

double relative_rate(const Params& p, double theta) {
  return 1.0 - escape_term(p, theta) / influx_term(p, theta);
}

double exact_radius(const Params& p, double theta, double r0, double t) {
  const double u = r0 * r0 + area_rate(p, theta) * t;
  return u > 0 ? std::sqrt(u) : 0.0;
}

double exact_collapse_time(const Params& p, double theta, double r0) {
  const double c = area_rate(p, theta);
  return c < 0 ? r0 * r0 / -c : std::numeric_limits<double>::infinity();
}

AggregateSolution solve_aggregate(const Params& p, double theta, double r0,
                                  const std::vector<double>& times, const SolverOptions& opt) {
  const bool marginal = std::fabs(relative_rate(p, theta)) <= kMarginalRelRate;
  // At the threshold the rate is zero to within rounding; integrating that rounding noise would
  // invent a collapse (or growth) on a time scale of 1e16 s, so it is set to exactly zero.
  const double c = marginal ? 0.0 : area_rate(p, theta);
  const AreaSolution a = integrate_area([c](double) { return c; }, r0 * r0,
                                        std::numeric_limits<double>::infinity(), times, opt);
  AggregateSolution s;
  s.t = a.t;
  static_cast<SolveSummary&>(s) = a;
  for (size_t i = 0; i < a.u.size(); ++i) {
    const double r = std::sqrt(a.u[i]);
    s.r.push_back(r);
    const bool gone =
        (a.outcome == Outcome::kCollapses && a.t[i] >= a.t_event) || a.outcome == Outcome::kEmpty;
    if (gone || c == 0.0)
      s.drdt.push_back(0.0);
    else
      s.drdt.push_back(r > 0 ? c / (2 * r) : std::numeric_limits<double>::quiet_NaN());
  }
  return s;
}

std::vector<double> uniform_times(double t_end, int n) {
  std::vector<double> t(n);
  for (int i = 0; i < n; ++i) t[i] = t_end * i / (n - 1);
  t.back() = t_end;
  return t;
}

}  // namespace abrods::theory
