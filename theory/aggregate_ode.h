// The aggregate-size ODE of the infinite trap with an unlimited supply of rods:
//   dr/dt = phi v^2 tau / (r theta) - D_eff theta^alpha / r,
// equivalently d(r^2)/dt = 2 (phi v^2 tau / theta - D_eff theta^alpha), a constant.
#pragma once

#include <vector>

#include "area_integrator.h"
#include "params.h"

namespace abrods::theory {

// d(r^2)/dt in cm^2/s; theta in radians.
double area_rate(const Params& p, double theta);

// Net rate relative to the influx term; |value| below kMarginalRelRate counts as zero, because
// the two terms then cancel to within their rounding.
double relative_rate(const Params& p, double theta);
constexpr double kMarginalRelRate = 1e-12;

// Exact solution r(t) = sqrt(r0^2 + 2 c t), 0 after a collapse.
double exact_radius(const Params& p, double theta, double r0, double t);

// Exact collapse time r0^2 / (-2c) when the rate is negative, else +inf.
double exact_collapse_time(const Params& p, double theta, double r0);

struct AggregateSolution : SolveSummary {
  std::vector<double> t, r;
  std::vector<double> drdt;  // NaN where undefined (r = 0 with a nonzero rate)
};

// r(t) at the given times (s), starting from r0 (cm).
AggregateSolution solve_aggregate(const Params& p, double theta, double r0,
                                  const std::vector<double>& times, const SolverOptions& opt);

// n >= 2 equally spaced times from 0 to t_end.
std::vector<double> uniform_times(double t_end, int n);

}  // namespace abrods::theory
