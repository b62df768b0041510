#include <gtest/gtest.h>

#include <cmath>

#include "aggregate_ode.h"
#include "closed_form.h"

using namespace abrods::theory;

namespace {
void expect_finite(const AggregateSolution& s) {
  for (size_t i = 0; i < s.r.size(); ++i) {
    EXPECT_TRUE(std::isfinite(s.r[i])) << i;
    EXPECT_GE(s.r[i], 0.0) << i;
  }
}

// Compared in u = r^2: near a collapse r = sqrt(u) turns a rounding-level error in u into a
// large one in r, and u is what the theory makes linear in t.
void expect_matches_exact(const Params& p, double theta, double r0, const AggregateSolution& s,
                          double rel) {
  for (size_t i = 0; i < s.t.size(); ++i) {
    const double ex = exact_radius(p, theta, r0, s.t[i]);
    EXPECT_NEAR(s.r[i] * s.r[i], ex * ex, rel * std::max(ex * ex, r0 * r0) + 1e-300)
        << "t=" << s.t[i];
  }
}
}  // namespace

TEST(AggregateOde, GrowthMatchesExactOverWholeRange) {
  Params p;
  const double theta = deg_to_rad(40);
  const auto s = solve_aggregate(p, theta, 0.1, uniform_times(1000, 201), {});
  EXPECT_EQ(s.outcome, Outcome::kGrows);
  expect_matches_exact(p, theta, 0.1, s, 1e-9);
  expect_finite(s);
}

TEST(AggregateOde, CollapseTimeWithinItsErrorEstimate) {
  Params p;
  const double theta = deg_to_rad(100);
  for (const char* stepper : {"rk8pd", "rkf45", "rk2", "msadams", "msbdf", "bsimp", "rk4imp"}) {
    SolverOptions o;
    o.stepper = stepper;
    const auto s = solve_aggregate(p, theta, 0.1, uniform_times(10, 101), o);
    ASSERT_EQ(s.outcome, Outcome::kCollapses) << stepper;
    const double exact = exact_collapse_time(p, theta, 0.1);
    EXPECT_LE(std::fabs(s.t_event - exact), s.t_event_err + 1e-15 * exact) << stepper;
    EXPECT_LT(s.t_event_err, 1e-8 * exact) << stepper;
    expect_finite(s);
    expect_matches_exact(p, theta, 0.1, s, 1e-8);
    for (size_t i = 0; i < s.t.size(); ++i) {
      if (s.t[i] > s.t_event) {
        EXPECT_EQ(s.r[i], 0.0);
      }
      EXPECT_TRUE(std::isfinite(s.drdt[i]) || s.r[i] == 0.0);
    }
  }
}

TEST(AggregateOde, CollapseJustAboveThreshold) {
  // A rate 1e-9 of the influx: the collapse takes ~1e8 longer and must still be found.
  Params p;
  const double theta = theta_c(p) * (1 + 1e-9);
  const double exact = exact_collapse_time(p, theta, 0.1);
  const auto s = solve_aggregate(p, theta, 0.1, uniform_times(2 * exact, 5), {});
  ASSERT_EQ(s.outcome, Outcome::kCollapses);
  EXPECT_NEAR(s.t_event, exact, 1e-6 * exact);
}

TEST(AggregateOde, ExactlyAtThresholdIsMarginal) {
  for (double alpha : {2.0, 3.0}) {
    Params p;
    p.alpha = alpha;
    const auto s = solve_aggregate(p, theta_c(p), 0.3, uniform_times(1e6, 11), {});
    EXPECT_EQ(s.outcome, Outcome::kMarginal);
    for (double r : s.r) EXPECT_EQ(r, 0.3);
    EXPECT_TRUE(std::isnan(s.t_event));
  }
}

TEST(AggregateOde, SmallAngleInfluxDiverges) {
  Params p;
  for (double theta : {1e-3, 1e-6, 1e-10}) {
    const auto s = solve_aggregate(p, theta, 0.1, uniform_times(100, 11), {});
    EXPECT_EQ(s.outcome, Outcome::kGrows);
    expect_matches_exact(p, theta, 0.1, s, 1e-9);
    expect_finite(s);
  }
}

TEST(AggregateOde, RatiosOverManyDecades) {
  for (double deff : {1e-12, 1e-6, 1e-3, 1.0, 1e3}) {
    for (double v : {1e-3, 1.0, 1e3}) {
      Params p;
      p.deff = deff;
      p.v = v;
      for (double scale : {0.5, 2.0}) {
        const double theta = std::min(theta_c(p) * scale, kPi);
        const double c = std::fabs(area_rate(p, theta));
        const double t_end = 3 * 0.01 / c;  // r0^2 / |c| is the only time scale
        const auto s = solve_aggregate(p, theta, 0.1, uniform_times(t_end, 31), {});
        expect_matches_exact(p, theta, 0.1, s, 1e-8);
        expect_finite(s);
        if (area_rate(p, theta) < 0) {
          ASSERT_EQ(s.outcome, Outcome::kCollapses) << deff << " " << v;
          EXPECT_NEAR(s.t_event, exact_collapse_time(p, theta, 0.1), 1e-8 * t_end);
        }
      }
    }
  }
}

TEST(AggregateOde, StartFromZero) {
  Params p;
  const double grow = deg_to_rad(30);
  const auto g = solve_aggregate(p, grow, 0.0, uniform_times(50, 11), {});
  EXPECT_EQ(g.outcome, Outcome::kGrows);
  expect_matches_exact(p, grow, 0.0, g, 1e-9);
  EXPECT_GT(g.r.back(), 0.0);
  EXPECT_TRUE(std::isnan(g.drdt.front()));  // dr/dt = +inf at r = 0: reported as undefined

  const auto e = solve_aggregate(p, deg_to_rad(150), 0.0, uniform_times(50, 11), {});
  EXPECT_EQ(e.outcome, Outcome::kEmpty);
  for (double r : e.r) EXPECT_EQ(r, 0.0);
  for (double d : e.drdt) EXPECT_EQ(d, 0.0);
}

TEST(AggregateOde, FlatTrapAtPi) {
  Params p;
  const auto s = solve_aggregate(p, kPi, 0.2, uniform_times(100, 11), {});
  EXPECT_EQ(s.outcome, Outcome::kCollapses);
  EXPECT_NEAR(s.t_event, exact_collapse_time(p, kPi, 0.2), 1e-9 * s.t_event);
}
