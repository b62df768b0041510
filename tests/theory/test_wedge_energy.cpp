#include <gtest/gtest.h>

#include <cmath>

#include "wedge_energy.h"

using namespace abrods::theory;

TEST(WedgeEnergy, PaperFormScalesAsThetaToAlphaAndLinearlyInR) {
  const double e = wedge_energy(2.0, 0.5, 3.0, 1.0, 0.11);
  EXPECT_NEAR(e, 2.0 * 0.125 / 0.11, 1e-12);
  EXPECT_NEAR(wedge_energy(2.0, 1.0, 3.0, 1.0, 0.11) / e, 8.0, 1e-12);
  EXPECT_NEAR(wedge_energy(2.0, 0.5, 3.0, 3.0, 0.11) / e, 3.0, 1e-12);
  EXPECT_NEAR(wedge_energy(2.0, 0.5, 2.0, 1.0, 0.11) / wedge_energy(2.0, 0.25, 2.0, 1.0, 0.11), 4.0,
              1e-12);
}

TEST(WedgeEnergy, CurvatureWallIsCubicDislocationWallQuadratic) {
  const double B = 3.0, K = 0.02, d = 0.45;
  for (double th : {1e-3, 0.1, 0.7}) {
    EXPECT_NEAR(curvature_wall_tension(B, K, 2 * th) / curvature_wall_tension(B, K, th), 8.0, 1e-9);
    EXPECT_NEAR(dislocation_wall_tension(K, d, 2 * th) / dislocation_wall_tension(K, d, th), 4.0,
                1e-9);
  }
  EXPECT_EQ(curvature_wall_tension(B, K, 0.0), 0.0);
  EXPECT_EQ(dislocation_wall_tension(K, d, 0.0), 0.0);
}

// The curvature-wall tension is the minimum of the 2D smectic energy
//   integral of (B/8)(s^2 - h'^2)^2 + (K/2) h''^2 dx,  s = theta/2,
// reached by h' = s tanh(s x / (2 lambda)). Integrate that profile by quadrature and compare.
TEST(WedgeEnergy, CurvatureWallMatchesTheWallProfileEnergy) {
  const double B = 2.0, K = 0.05, theta = 0.2;
  const double lam = std::sqrt(K / B), s = theta / 2, width = 2 * lam / s;
  double sum = 0;
  const int n = 200000;
  const double X = 40 * width, dx = 2 * X / n;
  for (int i = 0; i < n; ++i) {
    const double x = -X + (i + 0.5) * dx;
    const double p = s * std::tanh(x / width);
    const double pp = (s / width) / std::pow(std::cosh(x / width), 2);
    sum += (B / 8 * std::pow(s * s - p * p, 2) + K / 2 * pp * pp) * dx;
  }
  EXPECT_NEAR(curvature_wall_tension(B, K, theta), sum, 1e-6 * sum);
  // A profile that turns too fast or too slowly costs more: the tanh width is the minimum.
  for (double f : {0.7, 1.4}) {
    double other = 0;
    for (int i = 0; i < n; ++i) {
      const double x = -X + (i + 0.5) * dx, wd = f * width;
      const double p = s * std::tanh(x / wd);
      const double pp = (s / wd) / std::pow(std::cosh(x / wd), 2);
      other += (B / 8 * std::pow(s * s - p * p, 2) + K / 2 * pp * pp) * dx;
    }
    EXPECT_GT(other, sum) << f;
  }
}

TEST(WedgeEnergy, PrefactorsAndCrossover) {
  const double B = 1.0, K = 0.01, d = 0.45, w = 0.11;
  const double th = 0.9, r = 2.0;
  EXPECT_NEAR(wedge_energy(curvature_wall_G(B, K, w), th, 3, r, w),
              curvature_wall_tension(B, K, th) * r, 1e-12);
  EXPECT_NEAR(wedge_energy(dislocation_wall_G(K, d, w), th, 2, r, w),
              dislocation_wall_tension(K, d, th) * r, 1e-12);
  const double tx = wall_crossover_angle(B, K, d);
  EXPECT_NEAR(curvature_wall_tension(B, K, tx), dislocation_wall_tension(K, d, tx), 1e-12);
  EXPECT_LT(curvature_wall_tension(B, K, 0.5 * tx), dislocation_wall_tension(K, d, 0.5 * tx));
  EXPECT_GT(curvature_wall_tension(B, K, 2 * tx), dislocation_wall_tension(K, d, 2 * tx));
}
