// thetac-predict trap and supply: the finite trap with a finite supply of rods.
#include <cmath>
#include <limits>

#include "aggregate_ode.h"
#include "closed_form.h"
#include "command_params.h"
#include "commands.h"
#include "finite_trap.h"

namespace abrods::theory {

Report run_trap(const Args& a) {
  const Params p = params_from(a);
  if (p.supply <= p.phi)
    throw UsageError(
        "--supply: must exceed --phi (the box cannot be smaller than the trap); "
        "valid range (phi, inf]");
  const FiniteTrap trap{p, theta_from(a)};
  const double r0 = a.get("r0");
  if (r0 > trap.full_radius())
    throw UsageError("--r0: larger than the full trap, r_full = L sqrt(sin(theta)/theta) = " +
                     std::to_string(trap.full_radius()) + " cm; valid range [0, r_full] cm");
  const auto times = uniform_times(a.get("t-end"), static_cast<int>(a.get("points")));
  const TrapSolution s = solve_trap(trap, r0, times, solver_from(a));

  Report r;
  r.title = "finite trap (r^2 theta/2 <= A_t) with a finite supply (phi_r/F = S)";
  r.add("theta", rad_to_deg(trap.theta), "deg");
  if (std::isinf(p.arm))
    r.add_text("arm", "unbounded");
  else
    r.add("arm", p.arm, "cm");
  if (std::isinf(p.supply))
    r.add_text("supply", "unlimited");
  else
    r.add("supply", p.supply, "(phi_r/F)");
  r.add("trap_area", trap.trap_area(), "cm^2 (L^2 sin(theta)/2)");
  r.add("r_full", trap.full_radius(), "cm (L sqrt(sin(theta)/theta))");
  r.add("theta_c", rad_to_deg(theta_c(p)), "deg (onset: infinite supply)");
  r.add("theta_fill", rad_to_deg(fill_angle(p)), "deg (the trap fills below this)");
  r.add("eta_sat", trap.saturation_efficiency(), "(closed form, t -> inf)");
  r.add_text("outcome", outcome_name(s.outcome));
  r.add("t_event", s.t_event, "s (collapse or filling)", 10);
  r.add("t_event_err", s.t_event_err, "s", 3);
  r.columns = {"t_s", "r_cm", "eta", "phi_bulk"};
  for (size_t i = 0; i < s.t.size(); ++i)
    r.rows.push_back({s.t[i], s.r[i], s.eta[i], s.phi_bulk[i]});
  return r;
}

Report run_supply(const Args& a) {
  const Params base = params_from(a);
  const double lo = a.get("supply-min"), hi = a.get("supply-max");
  if (hi < lo) throw UsageError("--supply-max: must be >= --supply-min; valid range [min, inf)");
  const int n = static_cast<int>(a.get("points"));
  Report r;
  r.title = "theta_fill(phi_r/F): the trap fills completely below this angle";
  r.add("alpha", base.alpha);
  r.add("theta_c", rad_to_deg(theta_c(base)), "deg (phi_r/F -> inf)");
  r.notes.emplace_back("the last row is the unlimited supply, phi_r/F = inf (printed empty)");
  r.columns = {"supply", "phi_full", "theta_fill_rad", "theta_fill_deg"};
  for (int i = 0; i <= n; ++i) {
    Params p = base;
    // n log-spaced values, then the unlimited supply as the last row.
    p.supply = i < n ? lo * std::pow(hi / lo, n > 1 ? double(i) / (n - 1) : 0.0)
                     : std::numeric_limits<double>::infinity();
    const double phi_full =
        std::isinf(p.supply) ? p.phi : std::max(0.0, p.phi * (p.supply - 1) / (p.supply - p.phi));
    const double th = fill_angle(p);
    r.rows.push_back({p.supply, phi_full, th, rad_to_deg(th)});
  }
  return r;
}

}  // namespace abrods::theory
