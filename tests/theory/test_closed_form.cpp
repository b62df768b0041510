#include <gtest/gtest.h>

#include <cmath>

#include "aggregate_ode.h"
#include "closed_form.h"

using namespace abrods::theory;

TEST(ClosedForm, PaperEstimate) {
  // Kumar et al. (2019): phi v^2 tau / D_eff ~ 1.85, theta_c ~ 1 rad.
  Params p;
  EXPECT_NEAR(capture_escape_ratio(p), 0.1 * 0.34 * 0.34 * 0.16 / 1e-3, 1e-12);
  p.alpha = 2;
  EXPECT_NEAR(theta_c(p), 1.228, 5e-4);
  EXPECT_NEAR(rad_to_deg(theta_c(p)), 70.3, 0.05);
  p.alpha = 3;
  EXPECT_NEAR(theta_c(p), 1.166, 5e-4);
  EXPECT_NEAR(rad_to_deg(theta_c(p)), 66.8, 0.05);
}

TEST(ClosedForm, ThresholdIsWhereTheNetRateVanishes) {
  for (double alpha : {0.0, 1.0, 2.0, 3.0, 5.5}) {
    Params p;
    p.alpha = alpha;
    const double th = theta_c(p);
    EXPECT_LT(std::fabs(relative_rate(p, th)), 1e-13) << alpha;
    EXPECT_GT(area_rate(p, 0.99 * th), 0) << alpha;
    EXPECT_LT(area_rate(p, 1.01 * th), 0) << alpha;
  }
}

TEST(ClosedForm, ScalingWithDiffusivity) {
  Params p;
  p.alpha = 3;
  const double t1 = theta_c(p);
  p.deff *= 16;
  EXPECT_NEAR(theta_c(p), t1 / 2, 1e-12);  // 16^(-1/4) = 1/2
}

TEST(ClosedForm, MipsThresholdAndCaptureWidth) {
  Params p;
  EXPECT_NEAR(phi_c_mips(p), 0.11 / (0.34 * 0.16), 1e-12);
  EXPECT_NEAR(capture_width(p), 0.0544, 1e-12);
  p.v *= 2;
  EXPECT_NEAR(phi_c_mips(p), 0.11 / (0.68 * 0.16), 1e-12);
}

TEST(ClosedForm, TrapArea) {
  EXPECT_NEAR(trap_area(2.0, kPi / 2), 2.0, 1e-12);
  EXPECT_NEAR(trap_area(2.0, kPi / 6), 1.0, 1e-12);
  EXPECT_EQ(trap_area(2.0, kPi), 0.0);
}
