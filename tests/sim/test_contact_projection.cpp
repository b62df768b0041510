// Contact projection: after a step no two shapes overlap deeper than the
// tolerance, the pair's centre of mass stays put, and a pair across a seam is
// projected exactly as the same pair in the interior.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_args.h"
#include "sim.h"

using abrods::InitialRod;
using abrods::Scene;
using abrods::Sim;
using abrods::testing::scene_from;

namespace {

constexpr double kSlopMm = 0.005;  // Box2D's linear slop, 1 internal unit = 1 mm

// Two passive, noiseless rods side by side, their blunt ends overlapping by
// ~0.2 mm, at (x, y) cm in a 4 cm periodic box.
Scene overlapping_pair(bool projection, double x, double y) {
  Scene sc = scene_from({"--box.side", "4", "--v", "0", "--tau", "inf", "--count", "2",
                         "--contact.projection", projection ? "true" : "false"});
  sc.trap.enabled = false;
  auto wrap = [](double u) { return std::fmod(u + 8.0, 4.0); };
  sc.initial_rods = {InitialRod{0, wrap(x), wrap(y), 0.0},
                     InitialRod{0, wrap(x), wrap(y + 0.09), 0.0}};
  return sc;
}

b2Vec2 centre_of_mass(const Sim& sim) {
  return 0.5f * (sim.unwrapped_position(0) + sim.unwrapped_position(1));
}

TEST(ContactProjection, OneStepLeavesNoOverlapBeyondTheTolerance) {
  Sim plain(overlapping_pair(false, 2.0, 2.0));
  plain.step();
  ASSERT_GT(plain.max_overlap(), 10 * kSlopMm) << "Box2D alone corrects only part of it";

  Sim sim(overlapping_pair(true, 2.0, 2.0));
  const b2Vec2 c0 = centre_of_mass(sim);
  sim.step();
  EXPECT_LE(sim.max_overlap(), kSlopMm);
  const b2Vec2 c1 = centre_of_mass(sim);
  EXPECT_NEAR(c1.x, c0.x, 1e-4);
  EXPECT_NEAR(c1.y, c0.y, 1e-4);
}

TEST(ContactProjection, AcrossASeamAsInTheInterior) {
  // The same pair straddling the y = 0 seam: the rods must end where the
  // interior pair ends, shifted by the same amount.
  Sim inside(overlapping_pair(true, 2.0, 2.0));
  Sim seam(overlapping_pair(true, 2.0, -0.045));
  inside.step();
  seam.step();
  EXPECT_LE(seam.max_overlap(), kSlopMm);
  // Positions compared modulo the 40 mm box, after the 20.45 mm shift.
  auto wrapped = [](double d) { return d - 40.0 * std::round(d / 40.0); };
  for (int i = 0; i < 2; ++i) {
    const b2Vec2 a = inside.unwrapped_position(i), b = seam.unwrapped_position(i);
    EXPECT_NEAR(wrapped(b.x - a.x), 0.0, 1e-3) << "rod " << i;
    EXPECT_NEAR(wrapped(b.y - a.y + 20.45), 0.0, 1e-3) << "rod " << i;
    EXPECT_NEAR(seam.rods()[size_t(i)].body->GetAngle(), inside.rods()[size_t(i)].body->GetAngle(),
                1e-4);
  }
}

}  // namespace
