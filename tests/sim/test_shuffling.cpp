// Shuffling: the axial speed is v + u, u an Ornstein-Uhlenbeck process with
// <u^2> = sigma^2 and <u(t) u(0)> = sigma^2 exp(-t/tau_s), exact for any dt.
// Measured from free rods' displacements along their axes, compared within
// 4 standard errors (across rods, which are independent).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "free_rods.h"
#include "sim.h"
#include "stats.h"

using abrods::Sim;
using namespace abrods::testing;

TEST(Shuffling, AxialSpeedVarianceAndCorrelationTime) {
  const double v = 0.34, sigma = 0.1, tau_s = 0.1, dt = 0.005;
  Sim sim(free_rods(3000, dt,
                    {"--v", std::to_string(v), "--shuffle", std::to_string(sigma), "--shuffle-time",
                     std::to_string(tau_s)}));
  sim.run_for(0.2);
  const std::vector<double> u0 = step_axial_speeds(sim);
  std::vector<double> mean, var;
  for (double x : u0) {
    mean.push_back(x);
    var.push_back((x - v) * (x - v));
  }
  const Moments m = moments(mean), s2 = moments(var);
  EXPECT_NEAR(m.mean, v, 4.0 * m.se) << "mean axial speed";
  EXPECT_NEAR(s2.mean, sigma * sigma, 4.0 * s2.se) << "axial speed variance";
  std::cout << "shuffle: <V> " << m.mean << " +- " << m.se << " cm/s (v " << v << "), var "
            << s2.mean << " +- " << s2.se << " (sigma^2 " << sigma * sigma << ")\n";

  int done = 1;  // steps since u0 was sampled
  for (int lag : {5, 10, 20, 30}) {
    sim.run_for((lag - done) * dt);
    const std::vector<double> ut = step_axial_speeds(sim);
    done = lag + 1;
    std::vector<double> prod;
    for (size_t i = 0; i < ut.size(); ++i) prod.push_back((u0[i] - v) * (ut[i] - v));
    const Moments c = moments(prod);
    const double t = lag * dt;
    EXPECT_NEAR(c.mean, sigma * sigma * std::exp(-t / tau_s), 4.0 * c.se)
        << "correlation at t = " << t
        << " s: implied tau_s = " << -t / std::log(c.mean / (sigma * sigma));
    std::cout << "shuffle: C(" << t << " s) " << c.mean << " +- " << c.se << ", exact "
              << sigma * sigma * std::exp(-t / tau_s) << "\n";
  }
}

TEST(Shuffling, DtBoundCountsTheFluctuation) {
  // v + 4 sigma must not carry a rod a fifth of its tip width (0.035 cm) in dt.
  EXPECT_THROW(Sim(free_rods(10, 0.01, {"--shuffle", "0.5"})), abrods::SceneError);
  EXPECT_NO_THROW(Sim(free_rods(10, 0.01, {"--shuffle", "0.08"})));
}
