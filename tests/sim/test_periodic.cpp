// Periodic boundaries: a collision across a seam is the same collision as in
// the interior; rods are never lost; unwrapped positions are continuous.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "contact_geometry.h"
#include "scene_args.h"
#include "sim.h"
#include "units.h"

using abrods::InitialRod;
using abrods::Scene;
using abrods::Sim;
using abrods::testing::scene_from;

namespace {

// Two persistent rods meeting nearly head-on, slightly offset so that the
// collision also turns them, in a 4 cm periodic box.
Scene two_rods(double shift_x_cm, double shift_y_cm) {
  Scene sc = scene_from({"--box.side", "4", "--tau", "inf", "--count", "2", "--dt", "0.01"});
  sc.trap.enabled = false;
  auto wrap = [](double x) { return std::fmod(x + 8.0, 4.0); };
  sc.initial_rods = {InitialRod{0, wrap(1.5 + shift_x_cm), wrap(2.0 + shift_y_cm), 0.0},
                     InitialRod{0, wrap(2.5 + shift_x_cm), wrap(2.03 + shift_y_cm), M_PI}};
  return sc;
}

struct Pose {
  double x, y, a;
};

std::vector<std::vector<Pose>> trajectory(Scene sc, int steps) {
  Sim sim(sc);
  std::vector<std::vector<Pose>> out;
  for (int k = 0; k < steps; ++k) {
    sim.step();
    std::vector<Pose> frame;
    for (int i = 0; i < 2; ++i) {
      const b2Vec2 p = sim.unwrapped_position(i);
      frame.push_back({p.x, p.y, sim.rods()[size_t(i)].body->GetAngle()});
    }
    out.push_back(frame);
  }
  return out;
}

void expect_same_motion(double sx, double sy) {
  const int steps = 300;  // 3 s: the rods meet at ~0.8 s, then slide apart
  const auto interior = trajectory(two_rods(0.0, 0.0), steps);
  const auto seam = trajectory(two_rods(sx, sy), steps);
  const double dx = abrods::units::to_internal(sx), dy = abrods::units::to_internal(sy);
  double turned = 0.0;
  for (int k = 0; k < steps; ++k)
    for (int i = 0; i < 2; ++i) {
      const Pose& a = interior[size_t(k)][size_t(i)];
      const Pose& b = seam[size_t(k)][size_t(i)];
      // Positions differ only by the shift and by float rounding (positions
      // of ~40 units carry ~4e-6 units of rounding per operation).
      double ex = b.x - a.x - dx, ey = b.y - a.y - dy;
      ex -= 40.0 * std::round(ex / 40.0);
      ey -= 40.0 * std::round(ey / 40.0);
      ASSERT_NEAR(ex, 0.0, 2e-3) << "step " << k << " rod " << i;
      ASSERT_NEAR(ey, 0.0, 2e-3) << "step " << k << " rod " << i;
      ASSERT_NEAR(b.a, a.a, 2e-4) << "step " << k << " rod " << i;
      turned = std::max(turned, std::fabs(a.a - (i == 0 ? 0.0 : M_PI)));
    }
  // The collision must really have happened and turned the rods.
  EXPECT_GT(turned, 0.05);
}

}  // namespace

TEST(Periodic, CollisionAcrossVerticalSeamMatchesInterior) { expect_same_motion(2.0, 0.0); }
TEST(Periodic, CollisionAcrossHorizontalSeamMatchesInterior) {
  // Rotate the picture: meet across y = 0 by shifting the pair onto the seam.
  expect_same_motion(0.0, 2.0 - 0.015);
}
TEST(Periodic, CollisionAtCornerMatchesInterior) { expect_same_motion(2.0, 2.0 - 0.015); }

TEST(Periodic, UnwrappedPositionOfAFreeRodIsContinuous) {
  Scene sc = scene_from({"--trap.enabled", "false", "--box.side", "2", "--tau", "inf", "--count",
                         "1", "--dt", "0.01"});
  sc.initial_rods = {InitialRod{0, 1.0, 1.0, 0.3}};
  Sim sim(sc);
  const b2Vec2 p0 = sim.unwrapped_position(0);
  sim.run_for(30.0);  // 10.2 cm: five passes through the box in x
  const b2Vec2 p = sim.unwrapped_position(0);
  const double travelled = abrods::units::to_internal(0.34 * 30.0);
  EXPECT_NEAR(p.x - p0.x, travelled * std::cos(0.3), 1e-2);
  EXPECT_NEAR(p.y - p0.y, travelled * std::sin(0.3), 1e-2);
  const b2Vec2 c = sim.rods()[0].body->GetWorldCenter();
  EXPECT_GE(c.x, 0.0f);
  EXPECT_LT(c.x, 20.0f);
  EXPECT_LE(std::abs(sim.rods()[0].image[0]), 6);
  EXPECT_NE(sim.rods()[0].image[0], 0);
}

namespace {

// Area fraction 0.5 in a 5 cm box, 20 s of noisy motion across the seams;
// checks that every rod is kept, inside the box, and that the seams were used.
std::unique_ptr<Sim> dense_run(bool projection) {
  Scene sc = scene_from({"--trap.enabled", "false", "--box.side", "5", "--area-fraction", "0.5",
                         "--tau", "1", "--placement", "lattice", "--duration", "20",
                         "--contact.projection", projection ? "true" : "false"});
  auto sim = std::make_unique<Sim>(sc);
  const size_t n = sim->rods().size();
  EXPECT_GT(n, 350u);
  int crossed = 0;
  sim->run_for(20.0);
  EXPECT_EQ(sim->rods().size(), n);
  for (const auto& r : sim->rods()) {
    const b2Vec2 c = r.body->GetWorldCenter();
    EXPECT_TRUE(std::isfinite(c.x) && std::isfinite(c.y));
    EXPECT_GE(c.x, 0.0f);
    EXPECT_LT(c.x, 50.0f);
    EXPECT_GE(c.y, 0.0f);
    EXPECT_LT(c.y, 50.0f);
    crossed += r.image[0] != 0 || r.image[1] != 0;
  }
  EXPECT_GT(crossed, 10) << "the run must exercise the seams";
  return sim;
}

// Overlap depths (mm) of the touching points through a periodic image, and inside.
void seam_and_inside(const Sim& sim, std::vector<double>& seam, std::vector<double>& inside) {
  abrods::for_each_touching(sim, [&](b2Contact&, const abrods::ContactSide& a,
                                     const abrods::ContactSide& b, const abrods::FreshContact& f) {
    const bool image = a.shift.LengthSquared() > 0.0f || b.shift.LengthSquared() > 0.0f;
    for (int k = 0; k < f.manifold.pointCount; ++k)
      (image ? seam : inside).push_back(std::max(0.0f, -f.world.separations[k]));
  });
}

double mean(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m += x;
  return m / double(v.size());
}

}  // namespace

TEST(Periodic, DenseRunKeepsEveryRodAndSeamsOverlapLikeTheInterior) {
  const auto sim = dense_run(false);
  // Box2D's soft solver (no projection) leaves jammed, noisy active rods
  // overlapping; docs/model.md states the measured depths and this bound:
  // 90 % of the touching points within three quarters of a rod width.
  const auto depth = sim->overlap_depths();
  ASSERT_GT(depth.size(), 100u);
  EXPECT_LT(depth[depth.size() * 9 / 10], 0.8) << "90th percentile overlap (mm)";
  // The seam is no worse than the interior.
  std::vector<double> seam, inside;
  seam_and_inside(*sim, seam, inside);
  ASSERT_GT(seam.size(), 20u);
  EXPECT_LT(mean(seam), 2.0 * mean(inside) + 0.01) << "mean overlap through images vs inside (mm)";
}

TEST(Periodic, DenseRunWithProjectionOverlapsNoDeeperThanSlop) {
  const auto sim = dense_run(true);
  std::vector<double> seam, inside;
  seam_and_inside(*sim, seam, inside);
  ASSERT_GT(seam.size(), 10u);
  const auto depth = sim->overlap_depths();
  ASSERT_GT(depth.size(), 100u);
  EXPECT_LE(depth.back(), 0.005) << "deepest overlap (mm) against Box2D's linear slop";
}
