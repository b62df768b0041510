#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gtest/gtest.h>

#include <sstream>

#include "threshold_fit.h"

using namespace abrods::theory;

namespace {
// Synthetic sweep from known D_eff and alpha with Gaussian errors of sigma degrees.
std::string synthetic(const char* param, const std::vector<double>& values, double deff,
                      double alpha, double sigma, unsigned long seed, bool bounds = true) {
  Params p;
  p.deff = deff;
  p.alpha = alpha;
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, seed);
  std::ostringstream o;
  o << "param,value,thetac_deg,thetac_lo_deg,thetac_hi_deg,extra\n";
  for (double v : values) {
    const double th = model_thetac_deg(p,
                                       param == std::string("tau")   ? SweepParam::kTau
                                       : param == std::string("v")   ? SweepParam::kV
                                       : param == std::string("phi") ? SweepParam::kPhi
                                                                     : SweepParam::kNoise,
                                       v, {}) +
                      gsl_ran_gaussian(rng, sigma);
    o << param << "," << v << "," << th << ",";
    if (bounds)
      o << th - sigma << "," << th + sigma;
    else
      o << ",";
    o << ",ignored\n";
  }
  gsl_rng_free(rng);
  return o.str();
}
}  // namespace

TEST(ThresholdFit, ReadsTheAgreedColumns) {
  std::istringstream in(
      "param,value,thetac_deg,thetac_lo_deg,thetac_hi_deg\n"
      "tau,0.1,60,55,65\n"
      "tau,0.2,,,\n"
      "tau,0.3,80,78,82\n");
  const auto d = read_thresholds(in);
  EXPECT_EQ(d.param, SweepParam::kTau);
  ASSERT_EQ(d.points.size(), 2u);
  EXPECT_EQ(d.skipped, 1);
  EXPECT_DOUBLE_EQ(d.points[1].sigma_deg, 2.0);
  // Rows of different sweeps make one joint fit: each keeps its own param.
  std::istringstream mixed("param,value,thetac_deg\ntau,1,50\nv,1,50\ntau,2,60\n");
  const auto m = read_thresholds(mixed);
  ASSERT_EQ(m.points.size(), 3u);
  EXPECT_EQ(m.points[0].param, SweepParam::kTau);
  EXPECT_EQ(m.points[1].param, SweepParam::kV);
  EXPECT_EQ(m.param_name, "tau,v");
  std::istringstream unknown("param,value,thetac_deg\nmu,1,50\n");
  EXPECT_THROW(read_thresholds(unknown), std::runtime_error);
  std::istringstream bad("value,thetac_deg\n1,50\n");
  EXPECT_THROW(read_thresholds(bad), std::runtime_error);
}

TEST(ThresholdFit, RecoversDeffAndAlphaFromATauSweep) {
  const double deff = 2.5e-3, alpha = 2.6, sigma = 0.5;
  int within = 0;
  const int trials = 20;
  for (int seed = 1; seed <= trials; ++seed) {
    std::istringstream in(
        synthetic("tau", {0.02, 0.05, 0.1, 0.2, 0.4, 0.8, 1.6, 3.2}, deff, alpha, sigma, seed));
    const auto d = read_thresholds(in);
    Params start;  // deff = 1e-3, alpha = 2: both wrong on purpose
    const auto f = fit_thresholds(d, start, true, {});
    EXPECT_NEAR(f.deff, deff, 5 * f.deff_err) << seed;
    EXPECT_NEAR(f.alpha, alpha, 5 * f.alpha_err) << seed;
    EXPECT_LT(f.deff_err, 0.5 * deff);
    if (std::fabs(f.deff - deff) < f.deff_err && std::fabs(f.alpha - alpha) < f.alpha_err) ++within;
  }
  // 1-sigma intervals hold about 68% each; both together well over a quarter of the time.
  EXPECT_GE(within, trials / 4);
}

// The joint fit the science issue asks for: a tau sweep and a v sweep, one
// D_eff and alpha for both. Neither sweep alone pins both parameters as well.
TEST(ThresholdFit, JointFitOfTwoSweepsRecoversOneDeffAndAlpha) {
  const double deff = 1.5e-3, alpha = 2.4, sigma = 0.5;
  for (unsigned long seed = 1; seed <= 10; ++seed) {
    std::istringstream tau(synthetic("tau", {0.04, 0.1, 0.3, 1.0}, deff, alpha, sigma, seed));
    std::istringstream v(synthetic("v", {0.1, 0.2, 0.34, 0.6}, deff, alpha, sigma, 100 + seed));
    ThresholdData d = read_thresholds(tau);
    append_thresholds(d, read_thresholds(v));
    ASSERT_EQ(d.points.size(), 8u);
    EXPECT_EQ(d.param_name, "tau,v");
    const auto f = fit_thresholds(d, Params{}, true, {});
    EXPECT_NEAR(f.deff, deff, 5 * f.deff_err) << seed;
    EXPECT_NEAR(f.alpha, alpha, 5 * f.alpha_err) << seed;
    EXPECT_EQ(f.dof, 6);
    // Each row is predicted with its own sweep's parameter.
    Params q;
    q.deff = f.deff;
    q.alpha = f.alpha;
    EXPECT_NEAR(f.predicted_deg[5], model_thetac_deg(q, SweepParam::kV, 0.2, {}), 1e-9);
  }
  // An unbounded file makes the joint data unweighted.
  std::istringstream a(synthetic("tau", {0.1, 0.3}, deff, alpha, sigma, 1));
  std::istringstream b(synthetic("v", {0.2, 0.4}, deff, alpha, sigma, 2, false));
  ThresholdData d = read_thresholds(a);
  append_thresholds(d, read_thresholds(b));
  EXPECT_EQ(d.points[0].sigma_deg, 0.0);
}

// A row's own phi (the bulk area fraction at its threshold) is used for it,
// the swept value on top; an empty cell keeps the flags'.
TEST(ThresholdFit, RowsCarryTheirOwnConditions) {
  std::istringstream in(
      "param,value,thetac_deg,phi,tau\n"
      "v,0.34,60,0.05,\n"
      "v,0.34,60,,\n"
      "v,0.34,60,0.05,1.0\n");
  const auto d = read_thresholds(in);
  ASSERT_EQ(d.points.size(), 3u);
  Params p;
  Params q = p;
  q.phi = 0.05;
  EXPECT_NEAR(model_thetac_deg(p, d.points[0], {}), model_thetac_deg(q, SweepParam::kV, 0.34, {}),
              1e-12);
  EXPECT_NEAR(model_thetac_deg(p, d.points[1], {}), model_thetac_deg(p, SweepParam::kV, 0.34, {}),
              1e-12);
  q.tau = 1.0;
  EXPECT_NEAR(model_thetac_deg(p, d.points[2], {}), model_thetac_deg(q, SweepParam::kV, 0.34, {}),
              1e-12);
  EXPECT_LT(model_thetac_deg(p, d.points[0], {}), model_thetac_deg(p, d.points[1], {}));
  std::istringstream bad("param,value,thetac_deg,phi\nv,0.34,60,-1\n");
  EXPECT_THROW(read_thresholds(bad), std::runtime_error);
}

TEST(ThresholdFit, FixedAlphaAndUnweightedData) {
  const double deff = 4e-4;
  std::istringstream in(synthetic("v", {0.1, 0.2, 0.34, 0.5, 0.8}, deff, 3.0, 0.3, 7, false));
  Params start;
  start.alpha = 3.0;
  const auto f = fit_thresholds(read_thresholds(in), start, false, {});
  EXPECT_FALSE(f.weighted);
  EXPECT_EQ(f.alpha, 3.0);
  EXPECT_EQ(f.alpha_err, 0.0);
  EXPECT_NEAR(f.deff, deff, 4 * f.deff_err);
  EXPECT_EQ(f.dof, 4);
}

TEST(ThresholdFit, NoiseShortensPersistence) {
  Params p;
  const double quiet = model_thetac_deg(p, SweepParam::kNoise, 0.0, {});
  Params q = p;
  EXPECT_NEAR(quiet, model_thetac_deg(q, SweepParam::kTau, p.tau, {}), 1e-12);
  EXPECT_LT(model_thetac_deg(p, SweepParam::kNoise, 5.0, {}), quiet);
  // D_r = 2 * 0.1^2 with coef 2 and power 2 equals D_r = 0.02 given directly.
  EXPECT_NEAR(model_thetac_deg(p, SweepParam::kNoise, 0.1, {2.0, 2.0}),
              model_thetac_deg(p, SweepParam::kNoise, 0.02, {}), 1e-12);
}

TEST(ThresholdFit, TooFewPoints) {
  std::istringstream in("param,value,thetac_deg\nphi,0.1,70\n");
  EXPECT_THROW(fit_thresholds(read_thresholds(in), Params{}, false, {}), std::runtime_error);
}

TEST(ThresholdFit, FlatThresholdsDoNotPassForAnExponent) {
  // theta_c the same at every tau: the least-squares optimum runs off to
  // alpha -> infinity; the fit must say so rather than report it.
  std::istringstream in(
      "param,value,thetac_deg,thetac_lo_deg,thetac_hi_deg\n"
      "tau,2,125,120,130\ntau,5,124,119,129\ntau,10,126,121,131\ntau,20,125,120,130\n"
      "tau,50,124,119,129\n");
  const auto d = read_thresholds(in);
  try {
    fit_thresholds(d, Params{}, true, {});
    FAIL() << "a fit of alpha to flat thresholds was reported";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("do not constrain alpha"), std::string::npos) << e.what();
  }
  // With alpha fixed the same data still give a D_eff.
  EXPECT_GT(fit_thresholds(d, Params{}, false, {}).deff, 0.0);
}

TEST(ThresholdFit, FindsASmallAlphaFarFromTheStart) {
  // Thresholds that rise steeply with phi (alpha = 0.5): from the default start
  // (alpha = 2) the first Gauss-Newton step overshoots to alpha < -1, outside the
  // model. The fit must still walk to the optimum rather than stall at the start.
  const double deff = 1e-3, alpha = 0.5, sigma = 0.5;
  for (unsigned long seed = 1; seed <= 5; ++seed) {
    std::istringstream in(synthetic("phi", {0.05, 0.076, 0.08, 0.13}, deff, alpha, sigma, seed));
    const FitResult f = fit_thresholds(read_thresholds(in), Params{}, true, {});
    EXPECT_NEAR(f.alpha, alpha, 5 * f.alpha_err) << seed;
    EXPECT_NEAR(f.alpha, alpha, 0.3) << seed;  // a fit stalled at the start would be 2
    EXPECT_NEAR(f.deff, deff, 5 * f.deff_err) << seed;
    EXPECT_GT(f.iterations, 1) << seed;
  }
}

TEST(ThresholdFit, AnExponentNearMinusOneIsRefused) {
  // theta_c ~ phi^20 (alpha = -0.95): sigma(alpha) shrinks with 1 + alpha, so the fit
  // would look sharp; it is no exponent of the theory, and is refused as run off.
  std::istringstream in(synthetic("phi", {0.1, 0.1005, 0.101, 0.1015}, 1.8e-3, -0.95, 0.5, 1));
  try {
    fit_thresholds(read_thresholds(in), Params{}, true, {});
    FAIL() << "alpha near -1 was reported";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("far faster than the theory allows"), std::string::npos)
        << e.what();
  }
}

TEST(ThresholdFit, AsymmetricErrorsTakeTheBoundOnTheModelsSide) {
  // Bounds not centred on their estimate: 2 below, 6 above (a point at its bounds' end gets
  // the half-width on both sides).
  std::istringstream in(
      "param,value,thetac_deg,thetac_lo_deg,thetac_hi_deg\n"
      "tau,0.04,36,34,42\ntau,0.16,55,53,61\ntau,0.64,90,88,96\ntau,1.28,100,100,104\n");
  const auto d = read_thresholds(in);
  ASSERT_EQ(d.points.size(), 4u);
  EXPECT_DOUBLE_EQ(d.points[0].sigma_lo_deg, 2.0);
  EXPECT_DOUBLE_EQ(d.points[0].sigma_hi_deg, 6.0);
  EXPECT_DOUBLE_EQ(d.points[0].sigma_deg, 4.0);
  EXPECT_DOUBLE_EQ(d.points[3].sigma_lo_deg, 2.0);
  EXPECT_DOUBLE_EQ(d.points[3].sigma_hi_deg, 2.0);
  EXPECT_DOUBLE_EQ(row_sigma_deg(d.points[0], 40.0, true), 6.0);
  EXPECT_DOUBLE_EQ(row_sigma_deg(d.points[0], 30.0, true), 2.0);
  EXPECT_DOUBLE_EQ(row_sigma_deg(d.points[0], 30.0, false), 4.0);
  // chi^2 at the optimum is the sum of the residuals over the sigma on each model's side.
  for (const bool asym : {false, true}) {
    const auto f = fit_thresholds(d, Params{}, true, {}, asym);
    double chi2 = 0;
    for (size_t i = 0; i < d.points.size(); ++i) {
      const double r = (f.predicted_deg[i] - d.points[i].thetac_deg) /
                       row_sigma_deg(d.points[i], f.predicted_deg[i], asym);
      chi2 += r * r;
    }
    EXPECT_NEAR(f.chi2, chi2, 1e-9 * (1 + chi2)) << asym;
  }
  // The wide upper bounds let the model pass above the points more cheaply: the two fits differ.
  const auto sym = fit_thresholds(d, Params{}, true, {}, false);
  const auto asym = fit_thresholds(d, Params{}, true, {}, true);
  EXPECT_GT(std::fabs(asym.deff - sym.deff), 1e-3 * sym.deff);
}

TEST(ThresholdFit, AsymmetricErrorsRecoverTheTruthFromSkewedIntervals) {
  // Estimates scattered with a skewed law (below by |N(0, 1)|, above by |N(0, 3)|, each
  // equally likely), bounds at one sigma of each side: the truth is recovered within errors.
  const double deff = 2.5e-3, alpha = 2.0;
  Params p;
  p.deff = deff;
  p.alpha = alpha;
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  int within = 0;
  const int trials = 20;
  for (int seed = 1; seed <= trials; ++seed) {
    gsl_rng_set(rng, seed);
    std::ostringstream o;
    o << "param,value,thetac_deg,thetac_lo_deg,thetac_hi_deg\n";
    for (double t : {0.02, 0.05, 0.1, 0.2, 0.4, 0.8, 1.6, 3.2}) {
      const double truth = model_thetac_deg(p, SweepParam::kTau, t, {});
      // The interval [est - 1, est + 3] holds the truth in ~68 % of draws either way.
      const double u = gsl_rng_uniform(rng) < 0.5 ? -std::fabs(gsl_ran_gaussian(rng, 3.0))
                                                  : std::fabs(gsl_ran_gaussian(rng, 1.0));
      const double est = truth + u;
      o << "tau," << t << "," << est << "," << est - 1.0 << "," << est + 3.0 << "\n";
    }
    std::istringstream in(o.str());
    Params start;
    start.alpha = alpha;
    const auto f = fit_thresholds(read_thresholds(in), start, false, {}, true);
    EXPECT_NEAR(f.deff, deff, 5 * f.deff_err) << seed;
    if (std::fabs(f.deff - deff) < 2 * f.deff_err) ++within;
  }
  gsl_rng_free(rng);
  EXPECT_GE(within, 15);  // ~19 of 20 expected at 2 sigma
}
