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
#include <stdexcept>
#include <utility>

#include "effects/kick_noise.h"
#include "free_rods.h"
#include "sim.h"
#include "stats.h"

using abrods::Sim;
using namespace abrods::testing;

namespace {

// The exact mean-square angle's time offset: T/3 for kicks held one period,
// tau_k (1 - exp(-t/tau_k)) for kicks decaying in tau_k.
double lag(double t, double period, double persistence) {
  return persistence > 0.0 ? persistence * (1.0 - std::exp(-t / persistence)) : period / 3.0;
}

void check_kicks(double epsilon, double f, double dt, const std::string& law,
                 double persistence = 0.0,
                 const std::vector<double>& times = {0.25, 0.5, 1.0, 2.0}) {
  const int n = 2000;
  std::vector<std::string> keys{"--v",
                                "0",
                                "--epsilon",
                                std::to_string(epsilon),
                                "--drive-frequency",
                                std::to_string(f),
                                "--kick-speed",
                                law};
  if (persistence > 0.0)
    keys.insert(keys.end(), {"--kick-persistence", std::to_string(persistence)});
  Sim sim(free_rods(n, dt, keys));
  const double d_r = abrods::kick_rot_diffusion(sim.species()[0].def);
  const double period = 1.0 / f;
  std::vector<double> a0;
  for (double a : sim.rods().angle) a0.push_back(a);
  double done = 0.0;
  for (double t : times) {
    sim.run_for(t - done);
    done = t;
    std::vector<double> sq;
    for (size_t i = 0; i < a0.size(); ++i) {
      const double da = sim.rods().angle[i] - a0[i];  // the rods' angle is continuous
      sq.push_back(da * da);
    }
    const Moments m = moments(sq);
    const double eff = t - lag(t, period, persistence);
    const double exact = 2.0 * d_r * eff;
    EXPECT_NEAR(m.mean, exact, 4.0 * m.se)
        << "t = " << t << " s, epsilon = " << epsilon << ", f = " << f << ", dt = " << dt << ", "
        << law << ", persistence " << persistence << ": D_r measured " << m.mean / (2.0 * eff)
        << " +- " << m.se / (2.0 * eff) << ", mapping " << d_r;
    if (t == times.back())
      std::cout << "kick " << law << " epsilon " << epsilon << " f " << f << " dt " << dt
                << " persistence " << persistence << ": D_r measured " << m.mean / (2.0 * eff)
                << " +- " << m.se / (2.0 * eff) << ", mapping " << d_r << " 1/s\n";
  }
  ::testing::Test::RecordProperty("D_r_mapping", std::to_string(d_r));
}

}  // namespace

TEST(KickNoise, MappingAtThePapersValues) {
  // epsilon = 0.1 /cm, f = 200 Hz, Gamma = 7: v0 = 7 g / (2 pi 200) = 5.4627 cm/s,
  // D_r = epsilon^2 v0^2 / (2 f) = 7.46e-4 /s (peak), half that (phase).
  abrods::SpeciesDef s = abrods::species_defaults("A");
  s.configs.get<abrods::KickConfig>().epsilon = 0.1;
  EXPECT_NEAR(abrods::kick_plate_speed(s), 5.46272, 1e-5);
  EXPECT_NEAR(abrods::kick_rot_diffusion(s), 7.4603e-4, 1e-7);
  s.configs.get<abrods::KickConfig>().speed = abrods::KickSpeed::kPhase;
  EXPECT_NEAR(abrods::kick_rot_diffusion(s), 3.7302e-4, 1e-7);
}

TEST(KickNoise, PeakSpeedStepsLongerThanPeriod) { check_kicks(5.0, 200.0, 0.01, "peak"); }
TEST(KickNoise, PhaseSpeedStepsLongerThanPeriod) { check_kicks(7.0, 200.0, 0.01, "phase"); }
// At f = 25 Hz, T = 0.04 s spans four steps; v0 is 8 times the 200 Hz value.
TEST(KickNoise, StepsShorterThanPeriod) { check_kicks(0.3, 25.0, 0.01, "peak"); }

// Kicks that outlast the cycle add up (tau_k = 10 T): the short-time
// curvature (t < tau_k, where the spin is still correlated) and the diffusive
// regime, with steps shorter and longer than tau_k.
TEST(KickNoise, DecayingKicksShortSteps) {
  check_kicks(0.5, 200.0, 0.01, "peak", 0.05, {0.02, 0.05, 0.1, 0.5, 2.0});
}
TEST(KickNoise, DecayingKicksLongSteps) {
  check_kicks(1.0, 200.0, 0.02, "phase", 0.01, {0.02, 0.1, 0.5, 2.0});
}

TEST(KickNoise, PersistenceMapping) {
  // D_r = f epsilon^2 v0^2 tau_k^2 / 2: held kicks are tau_k = T.
  abrods::SpeciesDef s = abrods::species_defaults("A");
  s.configs.get<abrods::KickConfig>().epsilon = 0.1;
  const double held = abrods::kick_rot_diffusion(s);
  s.configs.get<abrods::KickConfig>().persistence = 1.0 / 200.0;
  EXPECT_NEAR(abrods::kick_rot_diffusion(s), held, 1e-15);
  s.configs.get<abrods::KickConfig>().persistence = 0.05;
  EXPECT_NEAR(abrods::kick_rot_diffusion(s), 100.0 * held, 1e-12);
}

// Friction at the impacts: kicks weaker than what one impact's friction can
// stop (epsilon < 3 mu_b (1 + e_b) / l = 0.22 /cm for the type-A rod) are
// stopped at the next impact, exactly as held kicks; stronger ones add up,
// and the orientation diffuses much faster than held kicks of that epsilon.
TEST(KickNoise, FrictionBelowItsThresholdIsHeldKicks) {
  auto run = [](const char* mode) {
    Sim sim(free_rods(300, 0.01, {"--v", "0", "--epsilon", "0.2", "--kick-persistence", mode}));
    sim.run_for(2.0);
    return sim.rods().angle;
  };
  EXPECT_EQ(run("friction"), run("cycle"));
  abrods::SpeciesDef s = abrods::species_defaults("A");
  EXPECT_NEAR(abrods::kick_friction_epsilon(s), 3 * 0.03 * 1.1 / 0.45, 1e-12);
}

TEST(KickNoise, FrictionAboveItsThresholdKicksAddUp) {
  auto msd = [](const char* mode) {
    Sim sim(free_rods(2000, 0.01, {"--v", "0", "--epsilon", "0.5", "--kick-persistence", mode}));
    const std::vector<double> a0 = sim.rods().angle;
    sim.run_for(4.0);
    std::vector<double> sq;
    for (size_t i = 0; i < a0.size(); ++i) sq.push_back(std::pow(sim.rods().angle[i] - a0[i], 2));
    return moments(sq);
  };
  const Moments held = msd("cycle"), friction = msd("friction");
  std::cout << "kick friction epsilon 0.5: msd(4 s) " << friction.mean << " +- " << friction.se
            << " against held " << held.mean << " +- " << held.se << "\n";
  EXPECT_GT(friction.mean - 4.0 * friction.se, 3.0 * (held.mean + 4.0 * held.se));
}

// Above epsilon*, the spin's random walk in its diffusive limit gives D_r = (5/8) (v0^2 / f)
// epsilon^6 / epsilon*^4 (kick_noise.h). Measured on free rods as the mean-square angle's slope
// between 1 s and 8 s, long after the spin's correlation time (0.06 s at epsilon 0.7, 0.13 s
// at 1.0) and its start from a single kick, which the slope leaves out (the angle itself lags
// 2 D_r t by a few percent). The limit is not exact: a direct simulation of the spin's walk
// (docs/noise-models.md) puts the exact D_r within 1 % +- 2 % of it at these epsilon, so the
// tolerance is 4 standard errors (of each rod's slope, over rods) plus 5 %.
TEST(KickNoise, FrictionMappingInTheDiffusiveLimit) {
  const double t1 = 1.0, t2 = 8.0;
  for (double epsilon : {0.7, 1.0}) {
    Sim sim(free_rods(
        2000, 0.01,
        {"--v", "0", "--epsilon", std::to_string(epsilon), "--kick-persistence", "friction"}));
    const double d_r = abrods::kick_friction_rot_diffusion(sim.species()[0].def);
    const std::vector<double> a0 = sim.rods().angle;
    sim.run_for(t1);
    const std::vector<double> a1 = sim.rods().angle;
    sim.run_for(t2 - t1);
    std::vector<double> slope;
    for (size_t i = 0; i < a0.size(); ++i)
      slope.push_back((std::pow(sim.rods().angle[i] - a0[i], 2) - std::pow(a1[i] - a0[i], 2)) /
                      (2.0 * (t2 - t1)));
    const Moments m = moments(slope);
    std::cout << "kick friction epsilon " << epsilon << ": D_r measured " << m.mean << " +- "
              << m.se << ", diffusive limit " << d_r << " 1/s\n";
    EXPECT_NEAR(m.mean, d_r, 4.0 * m.se + 0.05 * d_r) << "epsilon " << epsilon;
  }
  abrods::SpeciesDef s = abrods::species_defaults("A");
  s.configs.get<abrods::KickConfig>().speed = abrods::KickSpeed::kPhase;
  EXPECT_THROW(abrods::kick_friction_rot_diffusion(s), std::invalid_argument);
}

TEST(KickNoise, OffUnlessEpsilonGiven) {
  Sim off(free_rods(10, 0.01, {}));
  for (const auto& name : off.effect_names()) EXPECT_NE(name, "kick-noise");
  Sim on(free_rods(10, 0.01, {"--epsilon", "0.1"}));
  bool found = false;
  for (const auto& name : on.effect_names()) found |= name == "kick-noise";
  EXPECT_TRUE(found);
}
