// Periodic boundaries: a collision across a seam is the same collision as in
// the interior; rods are never lost; unwrapped positions are continuous.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "observables/contact_overlap.h"
#include "scene_args.h"
#include "sim.h"
#include "units.h"

using abrods::InitialRod;
using abrods::Scene;
using abrods::Sim;
using abrods::testing::scene_from;

namespace {

// Two persistent rods meeting nearly head-on, slightly offset and tilted so
// that the collision turns them, in a 4 cm periodic box.
Scene two_rods(double shift_x_cm, double shift_y_cm) {
  Scene sc = scene_from({"--box.side", "4", "--tau", "inf", "--count", "2", "--dt", "0.01"});
  sc.trap.enabled = false;
  auto wrap = [](double x) { return std::fmod(x + 8.0, 4.0); };
  sc.initial_rods = {InitialRod{0, wrap(1.5 + shift_x_cm), wrap(2.0 + shift_y_cm), 0.0},
                     InitialRod{0, wrap(2.5 + shift_x_cm), wrap(2.03 + shift_y_cm), M_PI - 0.05}};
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
      const abrods::Vec2d p = sim.unwrapped_position(i);
      frame.push_back({p.x, p.y, sim.rods().angle[size_t(i)]});
    }
    out.push_back(frame);
  }
  return out;
}

void expect_same_motion(double sx, double sy, double position_tol = 2e-3) {
  const int steps = 300;  // 3 s: the rods meet at ~0.8 s, then slide apart
  const auto interior = trajectory(two_rods(0.0, 0.0), steps);
  const auto seam = trajectory(two_rods(sx, sy), steps);
  const double dx = abrods::units::to_internal(sx), dy = abrods::units::to_internal(sy);
  double turned = 0.0;
  const double a0[2] = {0.0, M_PI - 0.05};
  for (int k = 0; k < steps; ++k)
    for (int i = 0; i < 2; ++i) {
      const Pose& a = interior[size_t(k)][size_t(i)];
      const Pose& b = seam[size_t(k)][size_t(i)];
      // Positions differ by the shift, by float rounding (positions of ~40
      // units carry ~4e-6 units of rounding per operation), and by Box2D's
      // order within the pair: its narrow phase picks the reference face with
      // a bias toward shape A, and a ghost, made later, may be B where the
      // rod itself was A. In a mirror-symmetric collision that flips which
      // rod turns; here (one rod tilted by 0.05 rad) it changes each turn by
      // up to 5 % (bounded at 10 %), and by up to 3e-4 rad as a contact
      // begins (bounded at 5e-4; a contact missed for a step is 1e-3).
      double ex = b.x - a.x - dx, ey = b.y - a.y - dy;
      ex -= 40.0 * std::round(ex / 40.0);
      ey -= 40.0 * std::round(ey / 40.0);
      ASSERT_NEAR(ex, 0.0, position_tol) << "step " << k << " rod " << i;
      ASSERT_NEAR(ey, 0.0, position_tol) << "step " << k << " rod " << i;
      ASSERT_NEAR(b.a, a.a, 5e-4 + 0.1 * std::fabs(a.a - a0[size_t(i)]))
          << "step " << k << " rod " << i;
      turned = std::max(turned, std::fabs(a.a - a0[i]));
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
// Off-centre: the rods meet past the seam, where rod 0's body has strayed
// 0.5 mm beyond the right edge (it wraps only kSlack past it) and rod 1 is
// 3.7 mm inside the left one. The filter keeps that pair only through rod 1's
// image, which must exist by then: the image margin once left out the slack,
// and the two overlapped by 0.07 mm before it appeared. Both ways round.
// (Positions within 5 um: the two rods slide along each other for 2 s after
// the turn, and the A/B order's small difference in the turn adds up.)
TEST(Periodic, CollisionPastTheRightEdgeMatchesInterior) { expect_same_motion(2.21, 0.0, 5e-3); }
TEST(Periodic, CollisionPastTheLeftEdgeMatchesInterior) { expect_same_motion(1.79, 0.0, 5e-3); }

TEST(Periodic, UnwrappedPositionOfAFreeRodIsContinuous) {
  Scene sc = scene_from({"--trap.enabled", "false", "--box.side", "2", "--tau", "inf", "--count",
                         "1", "--dt", "0.01"});
  sc.initial_rods = {InitialRod{0, 1.0, 1.0, 0.3}};
  Sim sim(sc);
  const abrods::Vec2d p0 = sim.unwrapped_position(0);
  sim.run_for(30.0);  // 10.2 cm: five passes through the box in x
  const abrods::Vec2d p = sim.unwrapped_position(0);
  const double travelled = abrods::units::to_internal(0.34 * 30.0);
  EXPECT_NEAR(p.x - p0.x, travelled * std::cos(0.3), 1e-2);
  EXPECT_NEAR(p.y - p0.y, travelled * std::sin(0.3), 1e-2);
  const abrods::Vec2d c = sim.rods().position[0];
  EXPECT_GE(c.x, 0.0);
  EXPECT_LT(c.x, 20.0);
  EXPECT_LE(std::abs(sim.rods().image[0][0]), 6);
  EXPECT_NE(sim.rods().image[0][0], 0);
}

TEST(Periodic, ImagesExistOnlyNearASeam) {
  // A rod has images only while it is within reach of an edge: after it has
  // crossed a seam and moved on into the interior, none is left (a wrap once
  // left behind an image with no shift, on the rod itself, for good).
  Scene sc = scene_from({"--trap.enabled", "false", "--box.side", "2", "--tau", "inf", "--count",
                         "1", "--dt", "0.01"});
  sc.initial_rods = {InitialRod{0, 1.0, 1.0, 0.3}};
  Sim sim(sc);
  int interior_steps = 0;
  for (int k = 0; k < 3000; ++k) {  // 30 s: five passes through the box in x
    sim.step();
    const abrods::Vec2d c = sim.rods().position[0];
    // 8 mm from every edge: beyond the image margin (two reaches of < 2.7 mm,
    // skin, slack and hysteresis: < 7.7 mm).
    const bool interior = c.x > 8.0 && c.x < 12.0 && c.y > 8.0 && c.y < 12.0;
    if (!interior) continue;
    ++interior_steps;
    ASSERT_EQ(sim.engine().image_bodies(), 0u) << "at step " << k << ", rod at " << c.x << ", "
                                               << c.y << " mm, image " << sim.rods().image[0][0];
  }
  EXPECT_GT(interior_steps, 100);
  EXPECT_NE(sim.rods().image[0][0], 0) << "the rod must have crossed a seam";
}

namespace {

// Area fraction 0.5 in a 5 cm box, 20 s of noisy motion across the seams, at
// dt 0.01 s (rods turning ~0.14 rad per step; docs/model.md, "Contacts");
// checks that every rod is kept, inside the box, and that the seams were used.
std::unique_ptr<Sim> dense_run(const char* box) {
  Scene sc = scene_from({"--trap.enabled", "false", "--box.side", "5", "--area-fraction", "0.5",
                         "--tau", "1", "--placement", "lattice", "--duration", "20", "--dt", "0.01",
                         "--substeps", "16", "--box.type", box});
  // The run as docs/model.md measured it, with no floor on a part's
  // substeps (at 16 substeps it binds where a step has 3 parts, and the
  // run's seam contacts then fall to 88 of the 100 asked for).
  sc.part_substeps = 1;
  auto sim = std::make_unique<Sim>(sc);
  const size_t n = sim->rods().size();
  EXPECT_GT(n, 350u);
  sim->run_for(20.0);
  EXPECT_EQ(sim->rods().size(), n);
  int crossed = 0;
  const abrods::Rods& rods = sim->rods();
  for (size_t i = 0; i < rods.size(); ++i) {
    const abrods::Vec2d c = rods.position[i];
    EXPECT_TRUE(std::isfinite(c.x) && std::isfinite(c.y));
    EXPECT_GE(c.x, 0.0);
    EXPECT_LT(c.x, 50.0);
    EXPECT_GE(c.y, 0.0);
    EXPECT_LT(c.y, 50.0);
    crossed += rods.image[i][0] != 0 || rods.image[i][1] != 0;
  }
  if (sim->box().periodic()) {
    EXPECT_GT(crossed, 10) << "the run must exercise the seams";
  }
  return sim;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[size_t(q * double(v.size() - 1))];
}

}  // namespace

TEST(Periodic, DenseRunKeepsEveryRodAndSeamsOverlapLikeTheInterior) {
  auto sim = dense_run("periodic");
  // docs/model.md states the measured depths at the end of this run (p90
  // 0.026 mm, deepest 0.081 mm among rods turning 0.14 rad per step, its
  // steps split in ~2 by engine.turn-sweep; unsplit, p90 0.0069 mm and
  // deepest 0.125 mm: a Box2D step of fewer substeps leaves its touching
  // points a little deeper); the bounds leave about a factor two for other
  // compilers' trajectories.
  const auto depth = abrods::measure_overlaps(*sim).depths;
  ASSERT_GT(depth.size(), 100u);
  EXPECT_LT(quantile(depth, 0.9), 0.05) << "90th percentile overlap (mm)";
  EXPECT_LT(depth.back(), 0.2) << "deepest overlap (mm)";
  // Pairs that meet across a seam overlap a little more than pairs inside:
  // the touching points of twenty snapshots, 0.5 s apart. Measured
  // (docs/model.md): p90 0.032 mm across seams against 0.023 mm inside; a
  // contact that begins within a step is solved image by image (the rod and
  // its image are tied only from the next step on).
  std::vector<double> seam, inside;
  for (int k = 0; k < 20; ++k) {
    sim->run_for(0.5);
    for (const auto& c : sim->contacts()) (c.through_image ? seam : inside).push_back(c.depth);
  }
  ASSERT_GT(seam.size(), 100u);
  EXPECT_LT(quantile(seam, 0.9), 0.06) << "90th percentile through images (mm)";
  EXPECT_LT(quantile(inside, 0.9), 0.05) << "90th percentile inside (mm)";
}
