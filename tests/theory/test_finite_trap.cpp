#include <gsl/gsl_integration.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "aggregate_ode.h"
#include "closed_form.h"
#include "finite_trap.h"

using namespace abrods::theory;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

FiniteTrap make(double theta_deg, double arm, double supply) {
  Params p;
  p.arm = arm;
  p.supply = supply;
  return {p, deg_to_rad(theta_deg)};
}

double inverse_rate(double u, void* trap) {
  return 1.0 / static_cast<FiniteTrap*>(trap)->area_rate(u);
}

// t(u1) = integral from u0 to u1 of du / g(u): an independent check of the integrator.
double time_to_reach(FiniteTrap& trap, double u0, double u1) {
  gsl_integration_workspace* w = gsl_integration_workspace_alloc(1000);
  gsl_function f{inverse_rate, &trap};
  double t, err;
  gsl_integration_qag(&f, u0, u1, 0, 1e-12, 1000, GSL_INTEG_GAUSS61, w, &t, &err);
  gsl_integration_workspace_free(w);
  return t;
}
}  // namespace

TEST(FiniteTrap, GeometryOfTheFullTrap) {
  const FiniteTrap t = make(60, 4.5, 1.2);
  EXPECT_NEAR(t.trap_area(), 0.5 * 4.5 * 4.5 * std::sqrt(3.0) / 2, 1e-12);
  const double rf = t.full_radius();
  EXPECT_LT(rf, 4.5);
  EXPECT_NEAR(t.efficiency(rf * rf), 1.0, 1e-12);
  EXPECT_NEAR(t.bulk_phi(0.0), 0.1, 1e-15);
  EXPECT_LT(t.bulk_phi(0.5 * t.trap_area()), 0.1);
}

TEST(FiniteTrap, LargeTrapAndSupplyRecoverTheInfiniteCase) {
  Params p;
  for (double theta_deg : {40.0, 100.0}) {
    const double theta = deg_to_rad(theta_deg);
    const auto times = uniform_times(theta_deg < 70 ? 500.0 : 2.0, 21);
    const auto inf = solve_aggregate(p, theta, 0.1, times, {});
    for (const auto& [arm, supply] :
         {std::pair{kInf, kInf}, std::pair{1e6, 1e6}, std::pair{1e4, kInf}}) {
      const auto s = solve_trap(make(theta_deg, arm, supply), 0.1, times, {});
      for (size_t i = 0; i < times.size(); ++i)
        EXPECT_NEAR(s.r[i] * s.r[i], inf.r[i] * inf.r[i], 1e-6 * (0.01 + inf.r[i] * inf.r[i]))
            << theta_deg << " " << arm << " " << supply << " t=" << times[i];
      EXPECT_EQ(s.outcome, inf.outcome);
    }
  }
  // theta_fill tends to theta_c as the supply grows.
  Params q;
  q.supply = 1e9;
  EXPECT_NEAR(fill_angle(q), theta_c(q), 1e-8);
  q.supply = kInf;
  EXPECT_EQ(fill_angle(q), theta_c(q));
}

TEST(FiniteTrap, DepletionSlowsGrowthAsTheIntegralSays) {
  FiniteTrap t = make(50, 4.5, 1.2);
  const auto times = uniform_times(3000, 31);
  const auto s = solve_trap(t, 0.1, times, {});
  for (size_t i = 1; i < times.size(); ++i) {
    const double ti = time_to_reach(t, 0.01, s.r[i] * s.r[i]);
    EXPECT_NEAR(ti, times[i], 1e-6 * times[i]) << i;
  }
  // Slower than the unlimited supply.
  Params p;
  EXPECT_LT(s.r.back(), exact_radius(p, t.theta, 0.1, times.back()));
}

TEST(FiniteTrap, SaturationMatchesTheSteadyState) {
  // Between theta_fill and theta_c the aggregate stops where the depleted bulk balances escape.
  FiniteTrap t = make(60, 4.5, 1.2);
  ASSERT_GT(t.theta, fill_angle(t.p));
  ASSERT_LT(t.theta, theta_c(t.p));
  const double eta = t.saturation_efficiency();
  EXPECT_GT(eta, 0.0);
  EXPECT_LT(eta, 1.0);
  const double at = t.trap_area();
  EXPECT_NEAR(t.area_rate(2 * eta * at / t.theta), 0.0, 1e-12);
  const auto s = solve_trap(t, 0.1, uniform_times(2e5, 11), {});
  EXPECT_NEAR(s.eta.back(), eta, 1e-6);
}

TEST(FiniteTrap, FillsBelowTheFillAngleCollapsesAboveThreshold) {
  FiniteTrap fill = make(30, 4.5, 1.2);
  ASSERT_LT(fill.theta, fill_angle(fill.p));
  EXPECT_EQ(fill.saturation_efficiency(), 1.0);
  const auto s = solve_trap(fill, 0.1, uniform_times(1e4, 11), {});
  ASSERT_EQ(s.outcome, Outcome::kFills);
  EXPECT_NEAR(s.eta.back(), 1.0, 1e-12);
  for (double r : s.r) EXPECT_LE(r, fill.full_radius());
  const double t_fill = time_to_reach(fill, 0.01, fill.full_radius() * fill.full_radius());
  EXPECT_NEAR(s.t_event, t_fill, s.t_event_err + 1e-9 * t_fill);
  EXPECT_LT(s.t_event_err, 1e-6 * t_fill);

  FiniteTrap gone = make(120, 4.5, 1.2);
  EXPECT_EQ(gone.saturation_efficiency(), 0.0);
  EXPECT_EQ(solve_trap(gone, 0.5, uniform_times(1e3, 11), {}).outcome, Outcome::kCollapses);
}

TEST(FiniteTrap, TooFewRodsNeverFill) {
  Params p;
  p.supply = 0.9;
  EXPECT_EQ(fill_angle(p), 0.0);
  FiniteTrap t{p, deg_to_rad(20)};
  EXPECT_LE(t.saturation_efficiency(), 0.9);
}
