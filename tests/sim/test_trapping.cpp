// Short versions of the trapping experiments (docs/experiments/ has the
// long ones): a narrow trap fills with persistent rods while a nearly flat
// one stays empty, and in a mixture with a large noise contrast the trap holds
// the persistent species far above its share of the bulk.
#include <gtest/gtest.h>

#include "scene_args.h"
#include "sim.h"

using abrods::Sim;
using abrods::testing::scene_from;

namespace {

// Mean of a time-series column over the last `window` seconds.
double late_mean(const Sim& sim, const char* column, double window) {
  const auto& rec = sim.recorder();
  return rec.stats(rec.column(column), sim.time() - window).mean;
}

}  // namespace

TEST(Trapping, NarrowTrapFillsFlatTrapStaysEmpty) {
  Sim narrow(scene_from({"--trap.theta", "40", "--tau", "20", "--dt", "0.02", "--seed", "3"}));
  narrow.run_for(100.0);
  Sim flat(scene_from({"--trap.theta", "170", "--box.side", "17.55", "--tau", "20", "--dt", "0.02",
                       "--seed", "3"}));
  flat.run_for(100.0);
  const double full = late_mean(narrow, "eta", 20.0), empty = late_mean(flat, "eta", 20.0);
  EXPECT_GT(full, 0.25) << "40 deg trap, persistent rods";
  EXPECT_LT(empty, 0.02) << "170 deg trap";
}

TEST(Trapping, MixtureWithNoiseContrastIsSorted) {
  // Equal numbers of persistent (tau 20 s) and noisy (tau 0.2 s) type-A rods.
  Sim sim(scene_from({"--config", "/dev/null", "--trap.theta", "60", "--species", "A,B", "--A.tau",
                      "20", "--B.tau", "0.2", "--A.count", "150", "--B.count", "150", "--dt",
                      "0.02", "--seed", "2"}));
  sim.run_for(100.0);
  const double a = late_mean(sim, "n_rest_A", 20.0), b = late_mean(sim, "n_rest_B", 20.0);
  ASSERT_GT(a + b, 10.0) << "the trap must hold rods at all";
  const double purity = a / (a + b), bulk = 0.5;
  EXPECT_GT(purity, bulk + 0.3) << "A share among trapped rods: " << purity;
}
