// Run-and-tumble rods (the R&T shape): the axial velocity is strongly bimodal,
// near 0 (tumbling) or near v (running), rarely in between, and the time
// fractions are t_run / (t_run + t_tumble) exactly: the mean axial speed is
// v t_run / (t_run + t_tumble). Each rod's time average is one independent
// sample; the means are compared within 4 standard errors across rods.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "free_rods.h"
#include "sim.h"
#include "stats.h"

using abrods::Sim;
using namespace abrods::testing;

TEST(RunAndTumble, BimodalAxialSpeedAndTimeFractions) {
  const double v = 0.34, t_run = 0.2, t_tumble = 0.5, dt = 0.01;
  const int n = 1000, samples = 600;
  Sim sim(free_rods(n, dt,
                    {"--shape", "rt", "--v", std::to_string(v), "--run-time", std::to_string(t_run),
                     "--tumble-time", std::to_string(t_tumble)}));
  ASSERT_NEAR(sim.species()[0].shape.length, 3.5, 1e-9) << "the R&T shape: 3.5 mm";
  std::vector<double> a0;
  for (double a : sim.rods().angle) a0.push_back(a);

  std::vector<double> run_share(n, 0.0), low(n, 0.0), high(n, 0.0), middle(n, 0.0);
  for (int k = 0; k < samples; ++k) {
    sim.run_for(2 * dt);
    const std::vector<double> s = step_axial_speeds(sim);
    for (int i = 0; i < n; ++i) {
      const double x = s[size_t(i)] / v;
      run_share[size_t(i)] += x / samples;
      low[size_t(i)] += (std::fabs(x) < 0.1) / double(samples);
      high[size_t(i)] += (std::fabs(x - 1.0) < 0.1) / double(samples);
      middle[size_t(i)] += (x > 0.25 && x < 0.75) / double(samples);
    }
  }
  const double p_run = t_run / (t_run + t_tumble);
  const Moments run = moments(run_share), lo = moments(low), hi = moments(high),
                mid = moments(middle);
  EXPECT_NEAR(run.mean, p_run, 4.0 * run.se) << "<V>/v is the running fraction";
  std::cout << "R&T: <V>/v " << run.mean << " +- " << run.se << " (t_run/(t_run+t_tumble) " << p_run
            << "); |V| < 0.1v: " << lo.mean << ", |V-v| < 0.1v: " << hi.mean
            << ", v/4 < V < 3v/4: " << mid.mean << "\n";
  // A step that holds a switch (rate 2 / (t_run + t_tumble)) is split between
  // the modes: at most 2 dt / (t_run + t_tumble) = 2.9 % of the samples.
  const double split = 2.0 * dt / (t_run + t_tumble);
  EXPECT_NEAR(lo.mean, 1.0 - p_run, 4.0 * lo.se + split) << "samples near 0";
  EXPECT_NEAR(hi.mean, p_run, 4.0 * hi.se + split) << "samples near v";
  EXPECT_LT(mid.mean, 0.5 * split) << "samples between v/4 and 3v/4";
  EXPECT_GT(lo.mean, 10.0 * mid.mean);
  EXPECT_GT(hi.mean, 5.0 * mid.mean);

  // With no other rotational noise, only tumbles turn the rods: after ~26
  // cycles each rod's direction has forgotten its start.
  std::vector<double> c;
  for (int i = 0; i < n; ++i) c.push_back(std::cos(sim.rods().angle[size_t(i)] - a0[size_t(i)]));
  const Moments cm = moments(c);
  EXPECT_NEAR(cm.mean, 0.0, 4.0 * cm.se) << "orientation memory after tumbles";
}

TEST(RunAndTumble, OffByDefaultAndRtShapeSelectable) {
  Sim plain(free_rods(10, 0.01, {}));
  for (const auto& name : plain.effect_names()) EXPECT_NE(name, "run-and-tumble");
  EXPECT_NEAR(plain.species()[0].shape.length, 4.5, 1e-9);
  Sim rt(free_rods(10, 0.01, {"--shape", "rt", "--run-time", "0.3"}));
  EXPECT_NEAR(rt.species()[0].shape.length, 3.5, 1e-9);
  EXPECT_NEAR(rt.species()[0].shape.width, 1.1, 1e-9);
  EXPECT_EQ(rt.species()[0].shape.pieces.size(), 2u) << "tapered in a single step";
}
