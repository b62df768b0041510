#include "area_integrator.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "steppers.h"

namespace abrods::theory {

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::kGrows:
      return "grows";
    case Outcome::kCollapses:
      return "collapses";
    case Outcome::kMarginal:
      return "marginal";
    case Outcome::kFills:
      return "fills";
    case Outcome::kEmpty:
      return "empty";
    case Outcome::kShrinks:
      return "shrinks";
  }
  return "unknown";
}

namespace {

struct Rhs {
  const std::function<double(double)>* g;
  double u_scale;
  long evals = 0;
};

int rhs_func(double, const double y[], double f[], void* params) {
  auto* r = static_cast<Rhs*>(params);
  ++r->evals;
  f[0] = (*r->g)(y[0]);
  return std::isfinite(f[0]) ? GSL_SUCCESS : GSL_EBADFUNC;
}

// Central difference: g is cheap and smooth, and only the implicit steppers need this.
int rhs_jac(double, const double y[], double* dfdy, double dfdt[], void* params) {
  auto* r = static_cast<Rhs*>(params);
  const double h = 1e-6 * std::max(std::fabs(y[0]), r->u_scale);
  r->evals += 2;
  dfdy[0] = ((*r->g)(y[0] + h) - (*r->g)(y[0] - h)) / (2 * h);
  dfdt[0] = 0.0;
  return GSL_SUCCESS;
}

struct DriverDeleter {
  void operator()(gsl_odeiv2_driver* d) const { gsl_odeiv2_driver_free(d); }
};
using Driver = std::unique_ptr<gsl_odeiv2_driver, DriverDeleter>;

Driver make_driver(gsl_odeiv2_system* sys, const SolverOptions& opt, double h0, double abs_tol) {
  const gsl_odeiv2_step_type* type = stepper_by_name(opt.stepper);
  if (!type) throw std::runtime_error("unknown GSL stepper '" + opt.stepper + "'");
  Driver d(gsl_odeiv2_driver_alloc_y_new(sys, type, h0, abs_tol, opt.rel_tol));
  if (!d) throw std::runtime_error("GSL could not allocate the ODE driver");
  gsl_odeiv2_driver_set_nmax(d.get(), 10000000);
  return d;
}

// u(t) restarted from the state (t0, u0) just before the crossing step.
double u_at(gsl_odeiv2_driver* d, double t0, double u0, double t) {
  gsl_odeiv2_driver_reset(d);
  double y[1] = {u0};
  double tt = t0;
  if (t > t0) {
    const int status = gsl_odeiv2_driver_apply(d, &tt, t, y);
    if (status != GSL_SUCCESS)
      throw std::runtime_error(std::string("GSL ODE driver failed: ") + gsl_strerror(status));
  }
  return y[0];
}

struct Crossing {
  double t;
  double err;
};

// Root of u(t) = level inside [a, b], where u(a) and u(b) straddle it. Newton uses du/dt = g(u),
// which is exact for this ODE, and falls back to bisection if it leaves the bracket.
Crossing locate(gsl_odeiv2_driver* d, const std::function<double(double)>& g, double level,
                double a, double ua, double b, double ub, double u_tol, long steps) {
  double lo = a, hi = b;
  const double sign_lo = ua - level;
  double t = a + (b - a) * (level - ua) / (ub - ua);
  double last_dt = hi - lo;
  for (int it = 0; it < 200; ++it) {
    const double u = u_at(d, a, ua, t);
    const double f = u - level;
    if ((f < 0) == (sign_lo < 0))
      lo = t;
    else
      hi = t;
    const double rate = g(u);
    double next = (rate != 0.0) ? t - f / rate : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    last_dt = std::fabs(next - t);
    t = next;
    if (last_dt <= 4e-16 * std::fabs(t) || hi - lo <= 4e-16 * std::fabs(t)) break;
  }
  // Each accepted step keeps its local error within u_tol, so the error in u at the crossing is
  // at most steps * u_tol; it maps to time through the crossing speed |g(level)|.
  // The bracket only measures the root finding; the integration error needs the bound.
  const double speed = std::fabs(g(level));
  const double bound = speed > 0 ? std::max<long>(steps, 1) * u_tol / speed : hi - lo;
  const double err = last_dt + bound;
  return {t, err};
}

}  // namespace

AreaSolution integrate_area(const std::function<double(double)>& g_in, double u0, double u_cap,
                            const std::vector<double>& times, const SolverOptions& opt,
                            double zero_rate) {
  gsl_set_error_handler_off();
  if (times.empty() || times.front() != 0.0)
    throw std::invalid_argument("integrate_area: times must start at 0");
  AreaSolution sol;
  sol.t = times;
  sol.u.assign(times.size(), u0);
  const double t_end = times.back();

  const double g0 = g_in(u0);
  if (std::fabs(g0) <= zero_rate) {
    sol.outcome = (u0 > 0) ? Outcome::kMarginal : Outcome::kEmpty;
    return sol;
  }
  if (u0 <= 0 && g0 < 0) {
    sol.outcome = Outcome::kEmpty;
    sol.u.assign(times.size(), 0.0);
    return sol;
  }
  if (u0 >= u_cap && g0 > 0) {
    sol.outcome = Outcome::kFills;
    sol.t_event = 0.0;
    sol.t_event_err = 0.0;
    sol.u.assign(times.size(), u_cap);
    return sol;
  }

  // Absolute tolerance on the scale u actually reaches, so that ratios over many decades keep
  // the same relative accuracy.
  // A shrinking aggregate never exceeds u0, so u0 is then the scale.
  double u_scale = g0 < 0 ? u0 : std::max(u0, std::fabs(g0) * t_end);
  if (std::isfinite(u_cap)) u_scale = std::min(std::max(u_scale, u0), std::max(u_cap, u0));
  if (!(u_scale > 0)) u_scale = std::fabs(g0) * t_end;
  const double abs_tol = opt.rel_tol * u_scale;

  const std::function<double(double)>& g = g_in;
  Rhs rhs{&g, u_scale};
  gsl_odeiv2_system sys{rhs_func, rhs_jac, 1, &rhs};
  const double h0 = std::min(t_end, u_scale / std::fabs(g0)) * 1e-6;
  Driver main = make_driver(&sys, opt, h0 > 0 ? h0 : 1e-12, abs_tol);
  Driver probe = make_driver(&sys, opt, h0 > 0 ? h0 : 1e-12, abs_tol);

  double t = 0.0, h = h0 > 0 ? h0 : 1e-12;
  double y[1] = {u0};
  size_t k = 1;
  while (k < times.size() && times[k] <= 0.0) ++k;
  while (k < times.size()) {
    const double t_prev = t, u_prev = y[0];
    const int status =
        gsl_odeiv2_evolve_apply(main->e, main->c, main->s, &sys, &t, times[k], &h, y);
    if (status != GSL_SUCCESS)
      throw std::runtime_error(std::string("GSL ODE step failed: ") + gsl_strerror(status));
    ++sol.steps;
    const bool hit_zero = y[0] <= 0.0;
    const bool hit_cap = y[0] >= u_cap;
    if (hit_zero || hit_cap) {
      const double level = hit_zero ? 0.0 : u_cap;
      const Crossing c = locate(probe.get(), g, level, t_prev, u_prev, t, y[0], abs_tol, sol.steps);
      sol.outcome = hit_zero ? Outcome::kCollapses : Outcome::kFills;
      sol.t_event = c.t;
      sol.t_event_err = c.err;
      // The crossing lies in (t_prev, t] and t <= times[k], so every remaining sample is past it.
      for (size_t j = k; j < times.size(); ++j) sol.u[j] = level;
      break;
    }
    while (k < times.size() && t >= times[k]) sol.u[k++] = y[0];
  }
  if (sol.outcome != Outcome::kCollapses && sol.outcome != Outcome::kFills)
    sol.outcome = (g(sol.u.back()) < 0) ? Outcome::kShrinks : Outcome::kGrows;
  sol.rhs_evals = rhs.evals;
  return sol;
}

}  // namespace abrods::theory
