// Fits D_eff (and optionally alpha) of theta_c = (phi v^2 tau / D_eff)^(1/(1+alpha)) to
// simulated thresholds by nonlinear least squares (GSL multifit_nlinear, trust region).
//
// CSV, one header line, columns found by name (extra columns ignored):
//   param,value,thetac_deg,thetac_lo_deg,thetac_hi_deg
// param is the swept parameter of the row (tau in s, v in cm/s, phi, or noise), the others
// taken from Params: rows of different params make a joint fit of several sweeps (one D_eff
// and alpha for all of them). lo/hi bound the threshold (e.g. the last trapping and first
// non-trapping angle); their half-difference is read as the standard error (sigma_deg;
// `thetac-predict fit --level` rescales it when the bounds are a wider interval). Rows with an
// empty thetac_deg are skipped. Optional columns phi, v and tau give a row its own values of those
// parameters (where a row's conditions differ in more than its swept one, e.g. the bulk area
// fraction at each threshold of a v sweep); an empty cell keeps the flags'. With asymmetric errors
// each row's residual is divided by the distance from thetac_deg to the bound on the model's side
// (thetac - lo where the model lies below, hi - thetac above), as for an interval that is not
// centred on its estimate (a bootstrap's, a Wilson crossing's).
#pragma once

#include <istream>
#include <limits>
#include <string>
#include <vector>

#include "params.h"

namespace abrods::theory {

enum class SweepParam { kTau, kV, kPhi, kNoise };

struct ThresholdPoint {
  double value;  // the swept parameter
  double thetac_deg;
  double sigma_deg;  // 0 if the file gave no bounds
  SweepParam param = SweepParam::kTau;
  // The row's own phi, v, tau (NaN: the flags'), applied before the swept value.
  double phi = std::numeric_limits<double>::quiet_NaN();
  double v = std::numeric_limits<double>::quiet_NaN();
  double tau = std::numeric_limits<double>::quiet_NaN();
  // The bounds' distances below and above thetac_deg (both the half-width where thetac_deg
  // is not strictly inside them); 0 without bounds.
  double sigma_lo_deg = 0.0, sigma_hi_deg = 0.0;
};

struct ThresholdData {
  SweepParam param = SweepParam::kTau;  // the first row's
  std::string param_name;               // every row's param, once each, comma-separated
  std::vector<ThresholdPoint> points;
  int skipped = 0;  // rows without a measured threshold
};

// Throws std::runtime_error naming the line on malformed input.
ThresholdData read_thresholds(std::istream& in);
// Appends b's points to a (a joint fit of several files): weighted only if both are.
void append_thresholds(ThresholdData& a, const ThresholdData& b);
// The name of a sweep parameter as the CSV spells it.
const char* sweep_param_name(SweepParam p);

// How a noise strength enters: an extra rotational diffusion D_r = coef * value^power (1/s)
// shortens the persistence time to 1 / (1/tau + D_r).
struct NoiseModel {
  double coef = 1.0;
  double power = 1.0;
};

// theta_c (degrees) at one value of the swept parameter, the others from p.
double model_thetac_deg(const Params& p, SweepParam param, double value, const NoiseModel& nm);
// theta_c (degrees) of one row: p with the row's own phi, v, tau, then its swept value.
double model_thetac_deg(const Params& p, const ThresholdPoint& pt, const NoiseModel& nm);

struct FitResult {
  double deff, deff_err;
  double alpha, alpha_err;  // alpha_err = 0 if alpha was held fixed
  double chi2;
  int dof;
  bool weighted;  // false: no bounds in the file, errors scaled by the residual scatter
  int iterations;
  std::vector<double> predicted_deg;
};

// The sigma a row's residual is divided by when the model gives model_deg.
double row_sigma_deg(const ThresholdPoint& pt, double model_deg, bool asymmetric);

// p.deff and p.alpha are the starting guesses (p.alpha is kept if !fit_alpha).
FitResult fit_thresholds(const ThresholdData& data, const Params& p, bool fit_alpha,
                         const NoiseModel& nm, bool asymmetric = false);

}  // namespace abrods::theory
