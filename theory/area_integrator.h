// Integrates an autonomous scalar ODE du/dt = g(u) for u = r^2 with GSL odeiv2, stopping at
// the two physical walls u = 0 (the aggregate has dissolved) and u = u_cap (the trap is full).
//
// Why u = r^2 and not r: dr/dt = g(u) / (2 r) diverges as r -> 0, so an r-integrator meets a
// singularity at every collapse and at every start from r = 0. In u the right-hand side is
// smooth (constant for the infinite trap) and extends past u = 0, so a step may overshoot the
// wall harmlessly and the crossing is located afterwards by a bracketed Newton iteration.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace abrods::theory {

struct SolverOptions {
  std::string stepper = "rk8pd";  // see docs/theory.md, "Work and precision"
  double rel_tol = 1e-10;         // relative tolerance; absolute = rel_tol * u scale
};

enum class Outcome {
  kGrows,      // still growing (or relaxing to a steady state) at the last time
  kCollapses,  // u reached 0 at t_event
  kMarginal,   // zero net rate: r stays at r0
  kFills,      // u reached u_cap at t_event (the trap is full) and stays there
  kEmpty,      // started at u = 0 with no positive rate: there never is an aggregate
  kShrinks,    // shrinking but not yet gone at the last time
};
const char* outcome_name(Outcome o);

// What happened during an integration, shared by every model's solution.
struct SolveSummary {
  Outcome outcome = Outcome::kGrows;
  double t_event = std::numeric_limits<double>::quiet_NaN();  // collapse or filling time, s
  double t_event_err = std::numeric_limits<double>::quiet_NaN();
  long rhs_evals = 0;
  long steps = 0;
};

struct AreaSolution : SolveSummary {
  std::vector<double> t;  // the requested times
  std::vector<double> u;  // r^2 at those times, within [0, u_cap]
};

// times must be non-decreasing and start at 0; u_cap may be +inf. A rate whose magnitude is
// below zero_rate at u0 counts as exactly zero. Throws std::runtime_error if GSL fails.
AreaSolution integrate_area(const std::function<double(double)>& g, double u0, double u_cap,
                            const std::vector<double>& times, const SolverOptions& opt,
                            double zero_rate = 0.0);

}  // namespace abrods::theory
