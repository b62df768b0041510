// thetac-predict fit: D_eff (and alpha) from simulated thresholds.
#include <gsl/gsl_cdf.h>

#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "closed_form.h"
#include "command_params.h"
#include "commands.h"
#include "csv_cells.h"
#include "threshold_fit.h"

namespace abrods::theory {

Report run_fit(const Args& a) {
  const std::string list = a.get_str("csv");
  const std::vector<std::string> paths = split_csv_cells(list);
  if (list.empty())
    throw UsageError(
        "--csv: required; valid: a CSV file with header "
        "param,value,thetac_deg,thetac_lo_deg,thetac_hi_deg, or several, comma-separated");
  ThresholdData data;
  for (const auto& path : paths) {
    if (path.empty())
      throw UsageError("--csv: empty entry in '" + list +
                       "'; valid: CSV file names separated by single commas");
    std::ifstream in(path);
    if (!in) throw UsageError("--csv: cannot read '" + path + "'; valid: a readable CSV file");
    try {
      append_thresholds(data, read_thresholds(in));
    } catch (const std::runtime_error& e) {
      throw UsageError("--csv: " + path + ": " + e.what());
    }
  }
  // The bounds are a two-sided interval at --level: its half-width is z sigma.
  const double level = a.get("level");
  const double z = gsl_cdf_ugaussian_Pinv(0.5 + 0.5 * level);
  for (auto& pt : data.points)
    for (double* s : {&pt.sigma_deg, &pt.sigma_lo_deg, &pt.sigma_hi_deg}) *s /= z;
  const std::string errors_kind = a.get_str("errors");
  if (errors_kind != "symmetric" && errors_kind != "asymmetric")
    throw UsageError("--errors: '" + errors_kind + "'; valid: symmetric or asymmetric");
  const bool asymmetric = errors_kind == "asymmetric";
  Params p = params_from(a);
  const NoiseModel nm{a.get("noise-coef"), a.get("noise-power")};
  const bool fit_alpha = a.has("fit-alpha");
  const FitResult f = fit_thresholds(data, p, fit_alpha, nm, asymmetric);

  Report r;
  r.title = "fit of theta_c = (phi v^2 tau / D_eff)^(1/(1+alpha)) to " + list;
  r.add_text("param", data.param_name);
  r.add("deff", f.deff, "cm^2/s");
  r.add("deff_err", f.deff_err, "cm^2/s (1 sigma)", 3);
  r.add("alpha", f.alpha, fit_alpha ? "" : "(fixed)");
  r.add("alpha_err", f.alpha_err, "(1 sigma)", 3);
  r.add("chi2", f.chi2);
  r.add("dof", f.dof);
  std::ostringstream errors;
  errors << std::setprecision(4) << "from thetac_lo/hi, a " << 100 * level << " % interval ("
         << (asymmetric ? "sigma = the distance to the bound on the model's side / "
                        : "sigma = half-width / ")
         << z << ")";
  r.add_text("errors",
             f.weighted ? errors.str() : "no bounds given: scaled by the residual scatter");
  r.add("skipped_rows", data.skipped, "(no measured threshold)");
  // A joint fit's rows say which sweep each belongs to: param_index counts
  // along the param scalar's list (0 = its first name).
  const std::vector<std::string> names = split_csv_cells(data.param_name);
  auto index_of = [&names](SweepParam p) {
    for (size_t k = 0; k < names.size(); ++k)
      if (names[k] == sweep_param_name(p)) return double(k);
    return -1.0;
  };
  r.columns = {"param_index", "value",         "measured_deg",
               "sigma_deg",   "predicted_deg", "residual_deg"};
  for (size_t i = 0; i < data.points.size(); ++i) {
    const auto& pt = data.points[i];
    const double sigma = f.weighted ? row_sigma_deg(pt, f.predicted_deg[i], asymmetric) : 0.0;
    r.rows.push_back({index_of(pt.param), pt.value, pt.thetac_deg, sigma, f.predicted_deg[i],
                      f.predicted_deg[i] - pt.thetac_deg});
  }
  return r;
}

}  // namespace abrods::theory
