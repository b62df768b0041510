// A free rod is a 2D active Brownian particle: for orientation a and centre r,
//   <cos(a(t) - a(0))> = exp(-t/tau),
//   MSD(t) = 4 D_t t + 2 v^2 tau [t - tau (1 - exp(-t/tau))].
// Many independent (non-interacting) rods with a fixed seed; each mean is
// compared with the exact value within 4 standard errors of the sample mean,
// plus the Euler scheme's own bias, which is computed exactly and must itself
// stay below 1 % at the documented dt <= tau/20.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_args.h"
#include "sim.h"
#include "stats.h"
#include "units.h"

using abrods::Sim;
using abrods::testing::moments;
using abrods::testing::Moments;
using abrods::testing::scene_from;

namespace {

double msd_exact(double t, double v, double tau, double dt_diff) {
  return 4.0 * dt_diff * t + 2.0 * v * v * tau * (t - tau * (1.0 - std::exp(-t / tau)));
}

// Exact mean of the Euler scheme x += v dt e(a_n) with Gaussian angle steps:
// <e_i . e_j> = q^|i-j|, q = exp(-dt/tau).
double msd_euler(int n, double dt, double v, double tau, double dt_diff) {
  const double q = std::exp(-dt / tau);
  double s = double(n);
  for (int k = 1; k < n; ++k) s += 2.0 * double(n - k) * std::pow(q, k);
  return 4.0 * dt_diff * n * dt + v * v * dt * dt * s;
}

void check_free_rods(double tau, double diffusion_cm2) {
  const double dt = std::min(tau / 20.0, 0.02);
  const int rods = 2000;
  const int steps = int(std::lround(10.0 * tau / dt));
  auto sc =
      scene_from({"--trap.enabled", "false", "--box.side", "10", "--count", std::to_string(rods),
                  "--tau", std::to_string(tau), "--dt", std::to_string(dt), "--diffusion",
                  std::to_string(diffusion_cm2), "--contact.rods-collide", "false", "--placement",
                  "overlapping", "--seed", "7"});
  Sim sim(sc);
  std::vector<abrods::Vec2d> r0;
  std::vector<double> a0;
  for (int i = 0; i < rods; ++i) {
    r0.push_back(sim.unwrapped_position(i));
    a0.push_back(sim.rods().angle[size_t(i)]);
  }
  const double v = 0.34;
  const std::vector<int> lags = {2, 5, steps / 20, steps / 10, steps / 4, steps / 2, steps};
  int done = 0;
  for (int lag : lags) {
    sim.run_for((lag - done) * dt);
    done = lag;
    std::vector<double> sq, co;
    for (int i = 0; i < rods; ++i) {
      const abrods::Vec2d p = sim.unwrapped_position(i);
      const double dx = abrods::units::to_cm(p.x - r0[size_t(i)].x);
      const double dy = abrods::units::to_cm(p.y - r0[size_t(i)].y);
      sq.push_back(dx * dx + dy * dy);
      co.push_back(std::cos(sim.rods().angle[size_t(i)] - a0[size_t(i)]));
    }
    const double t = lag * dt;
    const Moments m = moments(sq), c = moments(co);
    const double exact = msd_exact(t, v, tau, diffusion_cm2);
    const double bias = msd_euler(lag, dt, v, tau, diffusion_cm2) - exact;
    EXPECT_LT(std::fabs(bias), 0.01 * exact) << "Euler bias at t = " << t;
    EXPECT_NEAR(m.mean, exact, 4.0 * m.se + std::fabs(bias))
        << "MSD at t = " << t << " s, tau = " << tau;
    EXPECT_NEAR(c.mean, std::exp(-t / tau), 4.0 * c.se + 1e-12)
        << "orientation correlation at t = " << t << " s, tau = " << tau;
  }
}

}  // namespace

TEST(ActiveBrownian, FreeRodsTauShort) { check_free_rods(0.016, 0.0); }
TEST(ActiveBrownian, FreeRodsTauPaper) { check_free_rods(0.16, 0.0); }
TEST(ActiveBrownian, FreeRodsTauLong) { check_free_rods(1.6, 0.0); }
TEST(ActiveBrownian, FreeRodsWithTranslationalDiffusion) { check_free_rods(0.16, 5e-5); }

// engine.turn-sweep splits a step into parts with the same request: a rod
// that touches nothing turns by the same angle either way, ~2 rad in 1 s
// here, up to Box2D's float rotations (~1e-7 rad per substep, 50 steps of
// 24-50 substeps: measured 3.5e-5 rad).
TEST(ActiveBrownian, SplitStepsTurnAFreeRodByTheSameAngle) {
  auto run = [](const char* sweep) {
    auto sc = scene_from({"--trap.enabled", "false", "--box.type", "square", "--box.side", "20",
                          "--tau", "0.5", "--engine.turn-sweep", sweep, "--seed", "3"});
    sc.initial_rods = {abrods::InitialRod{0, 5.0, 5.0, 0.3},
                       abrods::InitialRod{0, 15.0, 15.0, 2.0}};
    Sim sim(sc);
    sim.run_for(1.0);
    return std::make_pair(sim.rods().angle, sim.largest_split());
  };
  const auto [whole, one] = run("off");
  const auto [parts, most] = run("0.001");
  EXPECT_EQ(one, 1);
  EXPECT_GT(most, 10) << "the steps were split";
  ASSERT_EQ(whole.size(), parts.size());
  for (size_t i = 0; i < whole.size(); ++i) EXPECT_NEAR(whole[i], parts[i], 2e-4);
}

TEST(Inertial, FreeRodRelaxesToItsSpeedAndDiffusesInAngle) {
  // Momentum relaxation time tau_m = 0.05 s: the angular velocity is an
  // Ornstein-Uhlenbeck process, so <cos da> = exp(-D_r [t - tau_m (1 - e^(-t/tau_m))]).
  const double tau = 1.0, tau_m = 0.05;
  const int rods = 1000;
  auto sc = scene_from({"--trap.enabled",
                        "false",
                        "--box.side",
                        "10",
                        "--count",
                        std::to_string(rods),
                        "--tau",
                        "1",
                        "--dt",
                        "0.001",
                        "--dynamics",
                        "inertial",
                        "--momentum-time",
                        "0.05",
                        "--contact.rods-collide",
                        "false",
                        "--placement",
                        "overlapping",
                        "--seed",
                        "11"});
  Sim sim(sc);
  sim.run_for(0.5);  // 10 tau_m: speed relaxed, angular velocity stationary
  std::vector<double> a0, speed;
  for (size_t i = 0; i < sim.rods().size(); ++i) {
    a0.push_back(sim.rods().angle[i]);
    speed.push_back(abrods::units::to_cm(abrods::length(sim.rods().velocity[i])));
  }
  const Moments v = moments(speed);
  EXPECT_NEAR(v.mean, 0.34, 0.01);
  sim.run_for(1.0);
  std::vector<double> co;
  for (size_t i = 0; i < a0.size(); ++i) co.push_back(std::cos(sim.rods().angle[i] - a0[i]));
  const Moments c = moments(co);
  const double t = 1.0;
  const double exact = std::exp(-(t - tau_m * (1.0 - std::exp(-t / tau_m))) / tau);
  // Box2D's implicit damping, v / (1 + h/tau_m) per step, shifts the
  // stationary variance by O(dt / tau_m) = 2 %: allowed for on top of 4 SE.
  EXPECT_NEAR(c.mean, exact, 4.0 * c.se + 0.02 * exact);
}

// Where engine.turn-sweep splits steps (walls make contacts possible; fast
// turns of 0.3-0.8 rad sweep past 0.07 cm), a free rod still follows the
// scheme whose MSD msd_euler gives exactly: every part drives along the axis
// the rod had at the step's start. Driving along each part's own axis gave
// an MSD 1.7 % low at one step and 1 % high at five (23 and 5 SE off).
// Rods within 1 cm of a wall at the start are left out (they may touch it).
TEST(ActiveBrownian, SplitStepsKeepTheSchemesExactMsd) {
  const double tau = 0.25, dt = 0.02, v = 0.34;
  auto sc =
      scene_from({"--trap.enabled", "false", "--box.type", "square", "--box.side", "60", "--count",
                  "3000", "--tau", "0.25", "--dt", "0.02", "--contact.rods-collide", "false",
                  "--placement", "overlapping", "--seed", "5"});
  Sim sim(sc);
  const size_t n = sim.rods().size();
  std::vector<abrods::Vec2d> r0;
  for (size_t i = 0; i < n; ++i) r0.push_back(sim.unwrapped_position(int(i)));
  const abrods::Vec2d lo = sim.box().lo(), size = sim.box().size();
  const double margin = abrods::units::to_internal(1.0);
  std::vector<size_t> inner;
  for (size_t i = 0; i < n; ++i)
    if (r0[i].x > lo.x + margin && r0[i].x < lo.x + size.x - margin && r0[i].y > lo.y + margin &&
        r0[i].y < lo.y + size.y - margin)
      inner.push_back(i);
  ASSERT_GT(inner.size(), n * 9 / 10);
  int done = 0;
  for (int lag : {1, 2, 5, 10, 20}) {
    sim.run_for((lag - done) * dt);
    done = lag;
    std::vector<double> sq;
    for (size_t i : inner) {
      const abrods::Vec2d p = sim.unwrapped_position(int(i));
      const double dx = abrods::units::to_cm(p.x - r0[i].x),
                   dy = abrods::units::to_cm(p.y - r0[i].y);
      sq.push_back(dx * dx + dy * dy);
    }
    const Moments m = moments(sq);
    const double exact = msd_euler(lag, dt, v, tau, 0.0);
    // 1e-4: Box2D's float positions (a step of 0.07 mm at 30 cm from the origin).
    EXPECT_NEAR(m.mean, exact, 4.0 * m.se + 1e-4 * exact) << "MSD after " << lag << " steps";
  }
  EXPECT_GE(sim.largest_split(), 2) << "no step was split: the test tests nothing";
}
