// thetac-predict ode: r(t) of the infinite trap beside the exact solution.
#include <cmath>

#include "aggregate_ode.h"
#include "closed_form.h"
#include "command_params.h"
#include "commands.h"

namespace abrods::theory {

Report run_ode(const Args& a) {
  const Params p = params_from(a);
  const double theta = theta_from(a);
  const double r0 = a.get("r0");
  const SolverOptions opt = solver_from(a);
  const auto times = uniform_times(a.get("t-end"), static_cast<int>(a.get("points")));
  const AggregateSolution s = solve_aggregate(p, theta, r0, times, opt);

  Report r;
  r.title = "dr/dt = phi v^2 tau/(r theta) - D_eff theta^alpha/r, integrated as u = r^2";
  r.add("theta", rad_to_deg(theta), "deg");
  r.add("theta_c", rad_to_deg(theta_c(p)), "deg");
  r.add("area_rate", area_rate(p, theta), "cm^2/s (d(r^2)/dt)");
  r.add_text("outcome", outcome_name(s.outcome));
  r.add("t_collapse", s.t_event, "s (numerical)", 12);
  r.add("t_collapse_err", s.t_event_err, "s (error estimate)", 3);
  r.add("t_collapse_exact", exact_collapse_time(p, theta, r0), "s", 12);
  r.add_text("stepper", opt.stepper);
  r.add("rhs_evals", static_cast<double>(s.rhs_evals));
  if (s.outcome == Outcome::kMarginal)
    r.notes.emplace_back("theta = theta_c to rounding: zero net rate, r stays at r0");
  if (s.outcome == Outcome::kCollapses)
    r.notes.emplace_back(
        "the aggregate dissolves at t_collapse (dr/dt diverges there); r = 0 after");
  r.columns = {"t_s", "r_cm", "r_exact_cm", "drdt_cm_per_s"};
  for (size_t i = 0; i < s.t.size(); ++i)
    r.rows.push_back({s.t[i], s.r[i], exact_radius(p, theta, r0, s.t[i]), s.drdt[i]});
  return r;
}

}  // namespace abrods::theory
