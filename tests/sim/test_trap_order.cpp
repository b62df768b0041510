// Order in the trap on hand-placed states: a perfect smectic (rods along the
// bisector in layers 1.1 rod lengths apart) has S = 1 and smectic order 1 and
// no tilt wall; two domains tilted by +-20 degrees have a 40 degree wall; a
// random placement has small S and smectic order; an empty trap gives the
// documented placeholders, never NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "observables/trap_order.h"
#include "random.h"
#include "recorder.h"
#include "scene_args.h"
#include "sim.h"
#include "units.h"

using abrods::Sim;
using abrods::TrapOrder;
using abrods::testing::scene_from;

namespace {

constexpr double kRodLength = 0.45, kRodWidth = 0.11;  // cm, type A
constexpr double kPi = abrods::units::kPi;

abrods::Scene trap_scene() {
  return scene_from({"--trap.theta", "60", "--tau", "inf", "--v", "0", "--count", "0"});
}

struct Frame {
  double apex_x, apex_y, depth, half;  // cm, cm, cm, rad
};

Frame trap_frame() {
  Sim empty(trap_scene());
  const auto& t = *empty.trap();
  return {abrods::units::to_cm(t.apex.x), abrods::units::to_cm(t.apex.y),
          abrods::units::to_cm(t.arm * std::cos(t.half_angle)), t.half_angle};
}

// Rods in layers across the bisector, pointing at the apex; the upper half
// turned by +tilt/2 and the lower by -tilt/2.
std::vector<abrods::InitialRod> layers(double spacing, double tilt) {
  const Frame f = trap_frame();
  std::vector<abrods::InitialRod> rods;
  for (double along = 0.8 * kRodLength; along + 0.5 * kRodLength < f.depth; along += spacing) {
    const double reach = (along - 0.5 * kRodLength) * std::tan(f.half) - kRodWidth;
    for (double y = 0.6 * kRodWidth; y < reach; y += 1.2 * kRodWidth)
      for (int side : {-1, 1})
        rods.push_back({0, f.apex_x + along, f.apex_y + side * y, kPi + side * 0.5 * tilt});
  }
  return rods;
}

TrapOrder measure(std::vector<abrods::InitialRod> rods) {
  abrods::Scene sc = trap_scene();
  sc.initial_rods = std::move(rods);
  Sim sim(sc);
  return abrods::measure_trap_order(sim);
}

}  // namespace

TEST(TrapOrder, PerfectSmectic) {
  const auto rods = layers(1.1 * kRodLength, 0.0);
  const TrapOrder o = measure(rods);
  EXPECT_EQ(o.rods, int(rods.size())) << "every placed rod is in the trap";
  EXPECT_GT(o.rods, 60);
  EXPECT_NEAR(o.nematic, 1.0, 1e-6);
  EXPECT_NEAR(o.smectic, 1.0, 1e-3);
  EXPECT_NEAR(abrods::units::to_cm(o.spacing), 1.1 * kRodLength, 0.011 * kRodLength);
  EXPECT_NEAR(o.tilt_deg, 0.0, 1e-3);
}

TEST(TrapOrder, TwoDomainsMakeATiltWall) {
  const TrapOrder o = measure(layers(1.1 * kRodLength, abrods::units::deg_to_rad(40.0)));
  EXPECT_NEAR(o.tilt_deg, 40.0, 1e-3);
  EXPECT_NEAR(o.nematic, std::cos(abrods::units::deg_to_rad(40.0)), 1e-3)
      << "two equal domains at +-20 degrees: S = cos 40";
}

TEST(TrapOrder, RandomPlacementIsDisordered) {
  const Frame f = trap_frame();
  abrods::Rng rng(5);
  std::vector<abrods::InitialRod> rods;
  while (rods.size() < 200) {
    const double along = f.depth * rng.uniform(),
                 across = f.depth * std::tan(f.half) * rng.uniform(-1, 1);
    if (std::fabs(across) >= along * std::tan(f.half)) continue;
    rods.push_back({0, f.apex_x + along, f.apex_y + across, rng.uniform(-kPi, kPi)});
  }
  const TrapOrder o = measure(rods);
  EXPECT_EQ(o.rods, 200);
  std::cout << "random placement, 200 rods: S " << o.nematic << ", smectic " << o.smectic
            << ", tilt " << o.tilt_deg << " deg\n";
  EXPECT_LT(o.nematic, 0.2);
  EXPECT_LT(o.smectic, 0.25);
  EXPECT_GE(o.tilt_deg, 0.0) << "both halves hold rods: the angle is measured";
}

TEST(TrapOrder, EmptyTrapGivesPlaceholdersInTheTimeSeries) {
  const TrapOrder o = measure({});
  EXPECT_EQ(o.rods, 0);
  EXPECT_EQ(o.nematic, 0.0);
  EXPECT_EQ(o.smectic, 0.0);
  EXPECT_EQ(o.tilt_deg, -1.0);

  Sim sim(scene_from(
      {"--trap.theta", "60", "--count", "30", "--duration", "1", "--output.sample-every", "0.5"}));
  sim.run_for(1.0);
  for (const char* c : {"trap_nematic", "trap_smectic", "trap_tilt"})
    ASSERT_GE(sim.recorder().column(c), 0) << c << " is in the time series";
  for (const auto& row : sim.recorder().rows())
    for (double x : row) EXPECT_TRUE(std::isfinite(x));
}

TEST(TrapOrder, PlaceholdersAreLeftOutOfMeans) {
  // The trap starts empty: the first samples' tilt is the placeholder -1,
  // later ones are angles; the mean is over the measured samples only.
  Sim sim(scene_from({"--duration", "30", "--output.sample-every", "1"}));
  sim.run_for(30.0);
  const auto& rec = sim.recorder();
  const int tilt = rec.column("trap_tilt");
  double sum = 0.0;
  int measured = 0, placeholders = 0;
  for (const auto& row : rec.rows()) {
    if (row[size_t(tilt)] == -1.0) {
      ++placeholders;
    } else {
      sum += row[size_t(tilt)];
      ++measured;
    }
  }
  ASSERT_GT(placeholders, 0);
  ASSERT_GT(measured, 0);
  const auto st = rec.stats(tilt, 0.0);
  EXPECT_EQ(st.samples, measured);
  EXPECT_NEAR(st.mean, sum / measured, 1e-12);
  // Only placeholders in the window: no mean at all, not -1.
  Sim empty(scene_from({"--trap.theta", "60", "--count", "30", "--output.sample-every", "0.5"}));
  empty.run_for(1.0);
  EXPECT_EQ(empty.recorder().stats(empty.recorder().column("trap_tilt"), 0.0).samples, 0);
}

TEST(TrapOrder, NoColumnsWithoutATrap) {
  Sim sim(scene_from({"--trap.enabled", "false", "--count", "10"}));
  EXPECT_LT(sim.recorder().column("trap_smectic"), 0);
}
