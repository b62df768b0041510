// The kick model's orientation diffuses as its mapping says. Kicks of angular
// velocity omega_k (variance s^2 = epsilon^2 <v_rel^2>), each held for one
// drive period T = 1/f at a random phase, give the exact mean-square angle
//   <(a(t) - a(0))^2> = 2 D_r (t - T/3)  for t >= T,  D_r = s^2 T / 2,
// (the triangular correlation of a random-phase piecewise-constant omega).
// Measured on free rods and compared within 4 standard errors, for both
// v_rel laws and for steps shorter and longer than T. Each step's turn stays
// below the solver's limit, so Box2D's angle is the unwrapped orientation.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "effects/kick_noise.h"
#include "free_rods.h"
#include "sim.h"
#include "stats.h"

using abrods::Sim;
using namespace abrods::testing;

namespace {

void check_kicks(double epsilon, double f, double dt, const std::string& law) {
  const int n = 2000;
  Sim sim(free_rods(n, dt,
                    {"--v", "0", "--epsilon", std::to_string(epsilon), "--drive-frequency",
                     std::to_string(f), "--kick-speed", law}));
  const double d_r = abrods::kick_rot_diffusion(sim.species()[0].def);
  const double period = 1.0 / f;
  std::vector<double> a0;
  for (double a : sim.rods().angle) a0.push_back(a);
  double done = 0.0;
  for (double t : {0.25, 0.5, 1.0, 2.0}) {
    sim.run_for(t - done);
    done = t;
    std::vector<double> sq;
    for (size_t i = 0; i < a0.size(); ++i) {
      const double da = sim.rods().angle[i] - a0[i];  // the rods' angle is continuous
      sq.push_back(da * da);
    }
    const Moments m = moments(sq);
    const double exact = 2.0 * d_r * (t - period / 3.0);
    EXPECT_NEAR(m.mean, exact, 4.0 * m.se)
        << "t = " << t << " s, epsilon = " << epsilon << ", f = " << f << ", dt = " << dt << ", "
        << law << ": D_r measured " << m.mean / (2.0 * (t - period / 3.0)) << " +- "
        << m.se / (2.0 * (t - period / 3.0)) << ", mapping " << d_r;
    if (t == 2.0)
      std::cout << "kick " << law << " epsilon " << epsilon << " f " << f << " dt " << dt
                << ": D_r measured " << m.mean / (2.0 * (t - period / 3.0)) << " +- "
                << m.se / (2.0 * (t - period / 3.0)) << ", mapping " << d_r << " 1/s\n";
  }
  ::testing::Test::RecordProperty("D_r_mapping", std::to_string(d_r));
}

}  // namespace

TEST(KickNoise, MappingAtThePapersValues) {
  // epsilon = 0.1 /cm, f = 200 Hz, Gamma = 7: v0 = 7 g / (2 pi 200) = 5.4627 cm/s,
  // D_r = epsilon^2 v0^2 / (2 f) = 7.46e-4 /s (peak), half that (phase).
  abrods::SpeciesDef s = abrods::species_defaults("A");
  s.epsilon = 0.1;
  EXPECT_NEAR(abrods::kick_plate_speed(s), 5.46272, 1e-5);
  EXPECT_NEAR(abrods::kick_rot_diffusion(s), 7.4603e-4, 1e-7);
  s.kick_speed = "phase";
  EXPECT_NEAR(abrods::kick_rot_diffusion(s), 3.7302e-4, 1e-7);
}

TEST(KickNoise, PeakSpeedStepsLongerThanPeriod) { check_kicks(5.0, 200.0, 0.01, "peak"); }
TEST(KickNoise, PhaseSpeedStepsLongerThanPeriod) { check_kicks(7.0, 200.0, 0.01, "phase"); }
// At f = 25 Hz, T = 0.04 s spans four steps; v0 is 8 times the 200 Hz value.
TEST(KickNoise, StepsShorterThanPeriod) { check_kicks(0.3, 25.0, 0.01, "peak"); }

TEST(KickNoise, OffUnlessEpsilonGiven) {
  Sim off(free_rods(10, 0.01, {}));
  for (const auto& name : off.effect_names()) EXPECT_NE(name, "kick-noise");
  Sim on(free_rods(10, 0.01, {"--epsilon", "0.1"}));
  bool found = false;
  for (const auto& name : on.effect_names()) found |= name == "kick-noise";
  EXPECT_TRUE(found);
}
