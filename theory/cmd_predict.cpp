// thetac-predict [predict]: the closed forms at one parameter set.
#include <cstdio>

#include "closed_form.h"
#include "command_params.h"
#include "commands.h"

namespace abrods::theory {

Report run_predict(const Args& a) {
  const Params base = params_from(a);
  Report r;
  r.title = "theta_c = (phi v^2 tau / D_eff)^(1/(1+alpha))";
  r.add("ratio", capture_escape_ratio(base), "(phi v^2 tau / D_eff)", 4);
  r.add("phi_c_mips", phi_c_mips(base), "(w / (v tau))", 4);
  r.add("capture_width", capture_width(base), "cm (v tau)", 4);
  r.columns = {"alpha", "thetac_rad", "thetac_deg", "ratio", "phi_c_mips", "capture_width_cm"};
  std::vector<double> alphas = {2.0, 3.0};
  if (a.has("alpha")) alphas = {base.alpha};
  for (double alpha : alphas) {
    Params p = base;
    p.alpha = alpha;
    const double th = theta_c(p);
    r.rows.push_back(
        {alpha, th, rad_to_deg(th), capture_escape_ratio(p), phi_c_mips(p), capture_width(p)});
    char line[160];
    std::snprintf(line, sizeof line, "alpha = %g: theta_c = %.3f rad (%.1f deg)", alpha, th,
                  rad_to_deg(th));
    r.notes.emplace_back(line);
  }
  return r;
}

}  // namespace abrods::theory
