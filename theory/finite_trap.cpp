#include "finite_trap.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "aggregate_ode.h"
#include "closed_form.h"

namespace abrods::theory {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

double FiniteTrap::trap_area() const {
  return std::isinf(p.arm) ? kInf : abrods::theory::trap_area(p.arm, theta);
}

double FiniteTrap::full_radius() const {
  if (std::isinf(p.arm)) return kInf;
  return theta >= kPi ? 0.0 : p.arm * std::sqrt(std::sin(theta) / theta);
}

double FiniteTrap::bulk_phi(double area) const {
  const double at = trap_area();
  if (std::isinf(p.supply) || std::isinf(at)) return p.phi;
  const double rods = p.supply * at;
  const double box = rods / p.phi;
  return std::max(0.0, (rods - area) / (box - area));
}

double FiniteTrap::area_rate(double u) const {
  Params q = p;
  q.phi = bulk_phi(0.5 * u * theta);
  return abrods::theory::area_rate(q, theta);
}

double FiniteTrap::efficiency(double u) const {
  const double at = trap_area();
  if (!(at > 0) || std::isinf(at)) return std::numeric_limits<double>::quiet_NaN();
  return 0.5 * u * theta / at;
}

double FiniteTrap::saturation_efficiency() const {
  // Steady state: phi_bulk(A*) = phi* = D_eff theta^(1+alpha) / (v^2 tau), solved for A*.
  const double phi_star = p.deff * std::pow(theta, 1 + p.alpha) / (p.v * p.v * p.tau);
  if (phi_star >= p.phi) return 0.0;
  if (std::isinf(p.supply)) return 1.0;
  const double eta = p.supply * (1 - phi_star / p.phi) / (1 - phi_star);
  return std::clamp(eta, 0.0, 1.0);
}

double fill_angle(const Params& p) {
  if (std::isinf(p.supply)) return theta_c(p);
  if (p.supply <= 1) return 0.0;
  Params q = p;
  q.phi = p.phi * (p.supply - 1) / (p.supply - p.phi);
  return theta_c(q);
}

TrapSolution solve_trap(const FiniteTrap& trap, double r0, const std::vector<double>& times,
                        const SolverOptions& opt) {
  const double r_full = trap.full_radius();
  const double u_cap = std::isinf(r_full) ? kInf : r_full * r_full;
  const double zero = kMarginalRelRate * 2 * influx_term(trap.p, trap.theta);
  const AreaSolution a = integrate_area([&trap](double u) { return trap.area_rate(u); }, r0 * r0,
                                        u_cap, times, opt, zero);
  TrapSolution s;
  s.t = a.t;
  static_cast<SolveSummary&>(s) = a;
  for (double u : a.u) {
    s.r.push_back(std::sqrt(u));
    s.eta.push_back(trap.efficiency(u));
    s.phi_bulk.push_back(trap.bulk_phi(0.5 * u * trap.theta));
  }
  return s;
}

}  // namespace abrods::theory
