#include "threshold_fit.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "closed_form.h"
#include "csv_cells.h"

namespace abrods::theory {

namespace {

bool to_number(const std::string& s, double& x) {
  if (s.empty()) return false;
  char* end = nullptr;
  x = std::strtod(s.c_str(), &end);
  return *end == '\0' && std::isfinite(x);
}

}  // namespace

const char* sweep_param_name(SweepParam p) {
  switch (p) {
    case SweepParam::kTau:
      return "tau";
    case SweepParam::kV:
      return "v";
    case SweepParam::kPhi:
      return "phi";
    case SweepParam::kNoise:
      return "noise";
  }
  return "?";
}

namespace {

SweepParam param_from(const std::string& s, int line) {
  if (s == "tau") return SweepParam::kTau;
  if (s == "v") return SweepParam::kV;
  if (s == "phi") return SweepParam::kPhi;
  if (s == "noise") return SweepParam::kNoise;
  throw std::runtime_error("line " + std::to_string(line) + ": param '" + s +
                           "' is not one of tau, v, phi, noise");
}

void add_name(ThresholdData& d, SweepParam p) {
  const std::string name = sweep_param_name(p);
  const std::string list = "," + d.param_name + ",";
  if (list.find("," + name + ",") != std::string::npos) return;
  d.param_name += (d.param_name.empty() ? "" : ",") + name;
}

}  // namespace

void append_thresholds(ThresholdData& a, const ThresholdData& b) {
  const bool weighted = (a.points.empty() || a.points[0].sigma_deg > 0) &&
                        (b.points.empty() || b.points[0].sigma_deg > 0);
  if (a.points.empty() && a.param_name.empty()) a.param = b.param;
  for (const auto& p : b.points) {
    a.points.push_back(p);
    add_name(a, p.param);
  }
  a.skipped += b.skipped;
  if (!weighted)
    for (auto& p : a.points) p.sigma_deg = p.sigma_lo_deg = p.sigma_hi_deg = 0;
}

ThresholdData read_thresholds(std::istream& in) {
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("empty file: no header line");
  const auto header = split_csv_cells(line);
  auto col = [&header](const std::string& name) {
    for (size_t j = 0; j < header.size(); ++j)
      if (header[j] == name) return static_cast<int>(j);
    return -1;
  };
  const int c_param = col("param"), c_value = col("value"), c_th = col("thetac_deg");
  const int c_lo = col("thetac_lo_deg"), c_hi = col("thetac_hi_deg");
  const int c_phi = col("phi"), c_v = col("v"), c_tau = col("tau");
  if (c_param < 0 || c_value < 0 || c_th < 0)
    throw std::runtime_error("header must name the columns param, value and thetac_deg");
  ThresholdData d;
  int n = 1;
  bool all_bounded = true;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \r") == std::string::npos) continue;
    const auto cells = split_csv_cells(line);
    const std::string where = "line " + std::to_string(n) + ": ";
    if (cells.size() != header.size())
      throw std::runtime_error(where + std::to_string(cells.size()) +
                               " fields, but the header has " + std::to_string(header.size()));
    auto cell = [&cells](int j) { return (j >= 0 && j < (int)cells.size()) ? cells[j] : ""; };
    const SweepParam sp = param_from(cell(c_param), n);
    if (d.param_name.empty()) d.param = sp;
    add_name(d, sp);
    ThresholdPoint pt{0, 0, 0, sp};
    // Optional per-row conditions; a cell that is there must be a positive number.
    for (auto [j, dst, name] : {std::tuple{c_phi, &pt.phi, "phi"}, std::tuple{c_v, &pt.v, "v"},
                                std::tuple{c_tau, &pt.tau, "tau"}}) {
      if (cell(j).empty()) continue;
      double x;
      if (!to_number(cell(j), x) || !(x > 0))
        throw std::runtime_error("line " + std::to_string(n) + ": " + name +
                                 " is not a positive number");
      *dst = x;
    }
    if (!to_number(cell(c_value), pt.value))
      throw std::runtime_error(where + "value '" + cell(c_value) + "' is not a number");
    // An empty threshold is a point with none measured (none in range); any
    // other text is a slip to name, not a row to drop.
    if (cell(c_th).empty()) {
      ++d.skipped;
      continue;
    }
    if (!to_number(cell(c_th), pt.thetac_deg))
      throw std::runtime_error(where + "thetac_deg '" + cell(c_th) + "' is not a number");
    double lo = 0, hi = 0;
    const bool has_lo = !cell(c_lo).empty(), has_hi = !cell(c_hi).empty();
    if (has_lo && !to_number(cell(c_lo), lo))
      throw std::runtime_error(where + "thetac_lo_deg '" + cell(c_lo) + "' is not a number");
    if (has_hi && !to_number(cell(c_hi), hi))
      throw std::runtime_error(where + "thetac_hi_deg '" + cell(c_hi) + "' is not a number");
    if (has_lo && has_hi && !(hi > lo))
      throw std::runtime_error(where + "thetac_lo_deg " + cell(c_lo) +
                               " is not below thetac_hi_deg " + cell(c_hi) +
                               ": an interval's bounds go low, then high");
    if (has_lo && has_hi) {
      pt.sigma_deg = 0.5 * (hi - lo);
      const bool inside = lo < pt.thetac_deg && pt.thetac_deg < hi;
      pt.sigma_lo_deg = inside ? pt.thetac_deg - lo : pt.sigma_deg;
      pt.sigma_hi_deg = inside ? hi - pt.thetac_deg : pt.sigma_deg;
    } else {
      all_bounded = false;
    }
    d.points.push_back(pt);
  }
  if (!all_bounded)
    for (auto& p : d.points) p.sigma_deg = p.sigma_lo_deg = p.sigma_hi_deg = 0;
  return d;
}

double model_thetac_deg(const Params& p, SweepParam param, double value, const NoiseModel& nm) {
  Params q = p;
  switch (param) {
    case SweepParam::kTau:
      q.tau = value;
      break;
    case SweepParam::kV:
      q.v = value;
      break;
    case SweepParam::kPhi:
      q.phi = value;
      break;
    case SweepParam::kNoise:
      q.tau = 1.0 / (1.0 / p.tau + nm.coef * std::pow(value, nm.power));
      break;
  }
  return rad_to_deg(theta_c(q));
}

double model_thetac_deg(const Params& p, const ThresholdPoint& pt, const NoiseModel& nm) {
  Params q = p;
  if (std::isfinite(pt.phi)) q.phi = pt.phi;
  if (std::isfinite(pt.v)) q.v = pt.v;
  if (std::isfinite(pt.tau)) q.tau = pt.tau;
  return model_thetac_deg(q, pt.param, pt.value, nm);
}

namespace {

// Beyond these the exponent is no longer the theory's (2 with dislocations, 3 without).
// Below the lower one theta_c would scale as the supply to a power above 10; near
// alpha = -1 the fit's sigma(alpha) = (1 + alpha) sigma(ln(1 + alpha)) shrinks to nothing,
// so a fit heading there must not pass for a sharp measurement.
constexpr double kMaxFittedAlpha = 20.0;
constexpr double kMinFittedAlpha = -0.9;

struct FitData {
  const ThresholdData* data;
  Params p;
  bool fit_alpha;
  NoiseModel nm;
  bool asymmetric;
};

// Parameters: x0 = ln D_eff (keeps D_eff positive, and the fit well scaled over decades),
// x1 = ln(1 + alpha) when fitted. The model needs 1 + alpha > 0; with alpha itself as the
// parameter a Gauss-Newton step from far off can cross alpha = -1, every trial step then
// leaves the model's domain and the trust region never moves. In ln(1 + alpha) no step can.
double alpha_of(double x1) { return std::expm1(x1); }

int residuals(const gsl_vector* x, void* params, gsl_vector* f) {
  const auto* fd = static_cast<const FitData*>(params);
  Params q = fd->p;
  q.deff = std::exp(gsl_vector_get(x, 0));
  if (fd->fit_alpha) q.alpha = alpha_of(gsl_vector_get(x, 1));
  if (!(q.alpha > -1.0) || !std::isfinite(q.alpha) || !std::isfinite(q.deff)) return GSL_EDOM;
  const auto& pts = fd->data->points;
  for (size_t i = 0; i < pts.size(); ++i) {
    const double m = model_thetac_deg(q, pts[i], fd->nm);
    gsl_vector_set(f, i, (m - pts[i].thetac_deg) / row_sigma_deg(pts[i], m, fd->asymmetric));
  }
  return GSL_SUCCESS;
}

}  // namespace

double row_sigma_deg(const ThresholdPoint& pt, double model_deg, bool asymmetric) {
  if (!(pt.sigma_deg > 0)) return 1.0;  // unweighted: scaled by the scatter afterwards
  if (!asymmetric) return pt.sigma_deg;
  return model_deg > pt.thetac_deg ? pt.sigma_hi_deg : pt.sigma_lo_deg;
}

FitResult fit_thresholds(const ThresholdData& data, const Params& p, bool fit_alpha,
                         const NoiseModel& nm, bool asymmetric) {
  gsl_set_error_handler_off();
  const size_t n = data.points.size();
  const size_t k = fit_alpha ? 2 : 1;
  if (n < k + 1)
    throw std::runtime_error("need at least " + std::to_string(k + 1) +
                             " measured thresholds to fit " + std::to_string(k) +
                             " parameter(s) with an error; have " + std::to_string(n));
  FitData fd{&data, p, fit_alpha, nm, asymmetric};
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = residuals;
  fdf.df = nullptr;  // finite-difference Jacobian: the model is cheap
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = k;
  fdf.params = &fd;
  gsl_multifit_nlinear_parameters fp = gsl_multifit_nlinear_default_parameters();
  gsl_multifit_nlinear_workspace* w =
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &fp, n, k);
  gsl_vector* x = gsl_vector_alloc(k);
  gsl_vector_set(x, 0, std::log(p.deff));
  if (fit_alpha) {
    if (!(p.alpha > -1.0)) throw std::runtime_error("the starting alpha must be above -1");
    gsl_vector_set(x, 1, std::log1p(p.alpha));
  }
  gsl_multifit_nlinear_init(x, &fdf, w);
  int info = 0;
  const int status =
      gsl_multifit_nlinear_driver(200, 1e-10, 1e-10, 1e-10, nullptr, nullptr, &info, w);
  FitResult r{};
  if (status != GSL_SUCCESS) {
    gsl_vector_free(x);
    gsl_multifit_nlinear_free(w);
    throw std::runtime_error(std::string("the fit did not converge: ") + gsl_strerror(status));
  }
  gsl_matrix* cov = gsl_matrix_alloc(k, k);
  gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, cov);
  const gsl_vector* f = gsl_multifit_nlinear_residual(w);
  double chi2;
  gsl_blas_ddot(f, f, &chi2);
  r.chi2 = chi2;
  r.dof = static_cast<int>(n - k);
  r.weighted = n > 0 && data.points[0].sigma_deg > 0;
  // Without given errors the residual scatter estimates them (the usual s^2 scaling).
  const double scale = r.weighted ? 1.0 : std::sqrt(chi2 / r.dof);
  const gsl_vector* best = gsl_multifit_nlinear_position(w);
  r.deff = std::exp(gsl_vector_get(best, 0));
  r.deff_err = r.deff * scale * std::sqrt(gsl_matrix_get(cov, 0, 0));
  r.alpha = fit_alpha ? alpha_of(gsl_vector_get(best, 1)) : p.alpha;
  // d alpha / d x1 = 1 + alpha: the error to first order, as for D_eff through ln D_eff.
  r.alpha_err = fit_alpha ? (1.0 + r.alpha) * scale * std::sqrt(gsl_matrix_get(cov, 1, 1)) : 0.0;
  r.iterations = static_cast<int>(gsl_multifit_nlinear_niter(w));
  gsl_matrix_free(cov);
  gsl_vector_free(x);
  gsl_multifit_nlinear_free(w);
  // Thresholds that hardly change with the parameter are fitted "best" by an
  // exponent alpha -> infinity (theta_c -> 1 rad whatever the supply) or by
  // D_eff -> 0: a converged fit of that kind is no measurement of either.
  if (fit_alpha && !(r.alpha < kMaxFittedAlpha && std::isfinite(r.alpha_err)))
    throw std::runtime_error(
        "alpha ran off to " + std::to_string(r.alpha) +
        ": the thresholds do not constrain alpha (theta_c hardly changes with " + data.param_name +
        "); fix it with --alpha");
  if (fit_alpha && !(r.alpha > kMinFittedAlpha))
    throw std::runtime_error("alpha ran off to " + std::to_string(r.alpha) +
                             ": theta_c changes with " + data.param_name +
                             " far faster than the theory allows; fix it with --alpha");
  if (!(r.deff > 0.0 && std::isfinite(r.deff) && std::isfinite(r.deff_err)))
    throw std::runtime_error("D_eff ran off to " + std::to_string(r.deff) +
                             ": the thresholds do not constrain it");
  Params q = p;
  q.deff = r.deff;
  q.alpha = r.alpha;
  for (const auto& pt : data.points) r.predicted_deg.push_back(model_thetac_deg(q, pt, nm));
  return r;
}

}  // namespace abrods::theory
