// Hard cases run to their end with every rod accounted for, nothing
// non-finite, no rod through a trap arm, and overlaps bounded: no contact
// deeper than a rod's full width (1.1 mm), i.e. no rod passes through another.
// Inputs that would break the physics are refused instead (test_bad_input).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/engine.h"
#include "observables/contact_overlap.h"
#include "scene_args.h"
#include "sim.h"
#include "units.h"

using abrods::InitialRod;
using abrods::Sim;
using abrods::testing::scene_from;

namespace {

// Watches each rod's side of each trap arm while the rod is alongside it;
// a change of side there means the rod went through the arm.
class ArmWatch {
 public:
  explicit ArmWatch(const Sim& sim) {
    if (!sim.trap()) return;
    const auto& t = *sim.trap();
    for (int s : {-1, 1}) {
      const double a = s * t.half_angle;
      arms_.push_back({t.apex, {std::cos(a), std::sin(a)}, t.arm, double(s)});
    }
    side_.assign(sim.rods().size() * 2, 0);
    thickness_ = abrods::units::to_internal(sim.scene().trap.thickness);
  }
  int crossings(const Sim& sim) {
    for (size_t i = 0; i < sim.rods().size(); ++i)
      for (size_t k = 0; k < arms_.size(); ++k) {
        const abrods::Vec2d d = sim.rods().position[i] - arms_[k].apex;
        const double along = d.x * arms_[k].dir.x + d.y * arms_[k].dir.y;
        // Distance from the arm's inner face, positive outward (into the arm).
        const double across = arms_[k].out * (d.x * -arms_[k].dir.y + d.y * arms_[k].dir.x);
        int& last = side_[2 * i + k];
        // Passing round the apex or a tip is allowed; so is wrapping round the
        // periodic box far from the arm: only a rod beside the arm is watched.
        if (along < 0.5 || along > arms_[k].length - 0.5 || std::fabs(across) > 5.0) {
          last = 0;
          continue;
        }
        // Inner side, outer side, or (0) a centre inside the arm's own width,
        // pressed in but not through: only inner <-> outer is a crossing.
        const int now = across < 0 ? -1 : (across > thickness_ ? 1 : 0);
        if (now == 0) continue;
        if (last != 0 && now != last) ++crossed_;
        last = now;
      }
    return crossed_;
  }

 private:
  struct Arm {
    abrods::Vec2d apex, dir;
    double length;
    double out;  // +1 if the arm lies to the left of dir, -1 to the right
  };
  std::vector<Arm> arms_;
  std::vector<int> side_;
  double thickness_ = 0.0;
  int crossed_ = 0;
};

// Overlaps are measured at the exact final poses (Engine::contacts). With
// Box2D v3's soft step at the defaults (docs/model.md, "Contacts") a jam
// keeps 90 % of its touching points within 0.05 mm and the deepest within
// 0.2 mm, the accuracy target of the default scene; the extreme cases below
// state their own bound. A rod-rod overlap beyond about half the tip width
// (0.175 mm) would begin to look like rods crossing.
void run_stable(abrods::Scene sc, double seconds, double max_overlap_mm = 0.2,
                double p90_overlap_mm = 0.05) {
  Sim sim(sc);
  const size_t n = sim.rods().size();
  ArmWatch watch(sim);
  const long steps = std::lround(seconds / sim.dt());
  for (long k = 0; k < steps; ++k) {
    sim.step();
    ASSERT_EQ(watch.crossings(sim), 0) << "a rod went through a trap arm by step " << k;
  }
  ASSERT_EQ(sim.rods().size(), n);
  const abrods::Rods& rods = sim.rods();
  for (size_t i = 0; i < rods.size(); ++i) {
    const abrods::Vec2d c = rods.position[i], v = rods.velocity[i];
    ASSERT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(rods.angle[i]));
    ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y));
    const abrods::Box& box = sim.box();
    if (box.periodic()) {
      ASSERT_GE(c.x, 0.0);
      ASSERT_LT(c.x, box.size().x);
      ASSERT_GE(c.y, 0.0);
      ASSERT_LT(c.y, box.size().y);
    } else {
      ASSERT_TRUE(box.can_hold(c, 0.0)) << "a rod left the " << box.type() << " box";
    }
  }
  for (const auto& row : sim.recorder().rows())
    for (double x : row) ASSERT_TRUE(std::isfinite(x));
  const auto d = abrods::measure_overlaps(sim).depths;
  if (!d.empty()) {
    EXPECT_LT(d.back(), max_overlap_mm) << "deepest overlap (mm)";
    EXPECT_LT(d[d.size() * 9 / 10], p90_overlap_mm) << "90th percentile overlap (mm)";
  }
}

}  // namespace

TEST(HardCases, NarrowTrapJamsAtTheApex) {
  run_stable(scene_from({"--trap.theta", "20", "--tau", "20"}), 40.0);
}

// The accuracy target of the default contact settings, in the costliest
// state: the default scene's trap filled by persistent rods, and the paper's
// 115 deg trap (each about 1 min of simulated filling).
TEST(HardCases, FilledDefaultTrapKeepsContactsHard) {
  run_stable(scene_from({"--tau", "20"}), 80.0);
}
TEST(HardCases, Filled115DegreeTrapKeepsContactsHard) {
  run_stable(scene_from({"--trap.theta", "115", "--tau", "20"}), 80.0);
}

TEST(HardCases, NearlyFlatTrap) {
  run_stable(scene_from({"--trap.theta", "170", "--box.side", "17.55", "--tau", "20"}), 20.0);
}

TEST(HardCases, DenseOverlappingStart) {
  // Area fraction 0.6, rods dropped on top of each other: Box2D must pull
  // them apart without blowing up (measured: p90 0.008 mm, deepest 0.38 mm
  // among noisy rods turning 0.14 rad per step).
  run_stable(scene_from({"--trap.enabled", "false", "--box.side", "4", "--area-fraction", "0.6",
                         "--placement", "overlapping", "--tau", "1"}),
             10.0, 0.6);
}

TEST(HardCases, HundredTimesTheSpeedAtTheLargestAllowedStep) {
  // dt = 0.02 cm / (2 x 34 cm/s), nearly the largest that is accepted.
  run_stable(scene_from({"--trap.theta", "60", "--v", "34", "--dt", "0.00029", "--tau", "20"}),
             1.0);
}

TEST(HardCases, HugeRotationalKicks) {
  // tau = 1e-4 s: every step turns a rod by ~14 rad. Turns over pi/4 are
  // applied directly, blocked where they would overlap; the few below it
  // (~3 %) sweep up to 2 mm and were the ones that turned rods into each
  // other (seeds 1-8 after 10 s: deepest 0.21-0.72 mm) until engine.turn-sweep
  // split their steps: now p90 0.0006-0.019 mm and deepest 0.003-0.17 mm
  // (docs/model.md). Bounded at twice the target's deepest.
  run_stable(scene_from({"--trap.theta", "90", "--tau", "1e-4"}), 10.0, 0.4, 0.05);
}

// Rods turning ~0.2 rad per step (tau = 1 s at dt 0.02 s) sweep their tips
// ~0.5 mm, beyond Box2D's speculative distance (0.2 mm): without splitting
// such steps they turn into neighbours they were not yet near (measured,
// seeds 1-2: deepest 0.66-1.12 mm at the end). With the default
// engine.turn-sweep (0.07 cm) each step is run in ~3 parts and the accuracy
// target holds (deepest 0.04-0.09 mm, p90 0.008-0.024 mm).
TEST(HardCases, FastTurningRodsInADenseBox) {
  for (const char* box : {"periodic", "square"})
    run_stable(scene_from({"--trap.enabled", "false", "--box.type", box, "--box.side", "6",
                           "--count", "400", "--tau", "1"}),
               10.0);
}

// The case above is hard: unsplit, its contacts are not held to the target.
TEST(HardCases, FastTurningRodsOverlapWithoutTurnSweep) {
  Sim sim(scene_from({"--trap.enabled", "false", "--box.side", "6", "--count", "400", "--tau", "1",
                      "--engine.turn-sweep", "off"}));
  sim.run_for(10.0);
  const auto d = abrods::measure_overlaps(sim).depths;
  ASSERT_FALSE(d.empty());
  EXPECT_GT(d.back(), 0.3) << "deepest overlap (mm) of unsplit fast-turning rods";
}

// A split step's parts keep at least engine.part-substeps substeps (never
// more than a whole step has): with 4 per part, a jammed plug at kick noise
// (epsilon 0.7, 100 deg trap, turn sweep 0.035 cm: 6 parts) held contacts
// deeper than 0.2 mm in 86 % of its samples with eta > 0.2; with 8, in 44 %
// (docs/experiments/plug-contacts.md; one seed, too long for a test).
TEST(HardCases, SplitStepsKeepEnoughSubsteps) {
  abrods::EngineDef d;
  d.substeps = 24;
  d.part_substeps = 8;
  {
    const abrods::Engine e(d);
    EXPECT_EQ(e.substeps_per_part(1), 24);
    EXPECT_EQ(e.substeps_per_part(2), 12);
    EXPECT_EQ(e.substeps_per_part(3), 8);
    EXPECT_EQ(e.substeps_per_part(6), 8);
    EXPECT_EQ(e.substeps_per_part(40), 8);
  }
  d.part_substeps = 1;  // as before the key: ceil(substeps / k)
  {
    const abrods::Engine e(d);
    EXPECT_EQ(e.substeps_per_part(6), 4);
    EXPECT_EQ(e.substeps_per_part(40), 1);
  }
  d.substeps = 4;
  d.part_substeps = 8;
  const abrods::Engine e(d);
  EXPECT_EQ(e.substeps_per_part(3), 4) << "never more than a whole step's substeps";
}

TEST(HardCases, NoRotationalNoise) {
  run_stable(scene_from({"--trap.theta", "90", "--tau", "1e6"}), 20.0);
}

TEST(HardCases, LargestDocumentedTimeStep) {
  // dt = 0.029 s: two rods at v = 0.34 cm/s close by 0.0197 cm per step,
  // just under Box2D's speculative distance (0.02 cm), the largest step
  // accepted at this speed; a 90 deg trap jammed for 100 s.
  run_stable(scene_from({"--trap.theta", "90", "--dt", "0.029", "--tau", "20"}), 100.0);
}

TEST(HardCases, LargestMeasuredTimeStep) {
  // dt = 0.044 s: two rods at v = 0.34 cm/s close by 0.0299 cm per step, 1.5
  // speculative distances (--engine.dt-bound 1.5, measured in this scene), the
  // largest step that bound accepts at this speed; a 90 deg trap jammed for 100 s.
  run_stable(scene_from({"--trap.theta", "90", "--dt", "0.044", "--engine.dt-bound", "1.5", "--tau",
                         "20"}),
             100.0);
}

TEST(HardCases, RodOnACornerAndOnASeam) {
  auto sc = scene_from({"--trap.enabled", "false", "--box.side", "4", "--tau", "0.5"});
  sc.initial_rods = {InitialRod{0, 0.0, 0.0, 0.7}, InitialRod{0, 4.0, 2.0, 3.0},
                     InitialRod{0, 2.0, 4.0, -1.0}, InitialRod{0, 4.0, 4.0, 2.0}};
  run_stable(sc, 30.0);
}

TEST(HardCases, OneRod) { run_stable(scene_from({"--trap.theta", "90", "--count", "1"}), 20.0); }

TEST(HardCases, ZeroRods) {
  auto sc = scene_from({"--trap.theta", "90", "--count", "0"});
  Sim sim(sc);
  sim.run_for(5.0);
  EXPECT_EQ(sim.rods().size(), 0u);
  const int eta = sim.recorder().column("eta");
  ASSERT_GE(eta, 0);
  for (const auto& row : sim.recorder().rows()) EXPECT_EQ(row[size_t(eta)], 0.0);
}

TEST(HardCases, WalledSquareAndScallopedCell) {
  run_stable(scene_from({"--trap.enabled", "false", "--box.type", "square", "--box.side", "5",
                         "--area-fraction", "0.3", "--tau", "5"}),
             20.0);
  run_stable(scene_from({"--trap.theta", "90", "--box.type", "circle", "--box.scallops", "40",
                         "--count", "150", "--tau", "20"}),
             20.0);
}
