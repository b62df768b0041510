// A style is one file: tests/sim/example_drift.cpp (an effect with a species
// key) and tests/sim/example_counter.cpp (an observer with two scene keys)
// are compiled into this suite and touch no other file. Their keys are in
// --help, --list-keys and the parser, and they act when a scene calls for them.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "keys/catalog.h"
#include "scene_args.h"
#include "sim.h"
#include "units.h"

using abrods::Sim;
using abrods::testing::scene_from;

TEST(Styles, AStyleInOneFileHasItsKeysInTheCatalogue) {
  std::ostringstream help, markdown, json;
  abrods::print_key_help(help);
  abrods::print_keys_markdown(markdown);
  abrods::print_keys_json(json);
  for (const std::string& text : {help.str(), markdown.str(), json.str()}) {
    EXPECT_NE(text.find("drift"), std::string::npos);
    EXPECT_NE(text.find("output.example-count"), std::string::npos);
  }
  EXPECT_NE(abrods::find_species_key("drift"), nullptr);
  EXPECT_NE(abrods::find_scene_key("output.example-every"), nullptr);
  // Range checks come from its table, as for any key.
  EXPECT_THROW(scene_from({"--drift", "11"}), abrods::SceneError);
}

TEST(Styles, AnEffectInOneFileActsOnlyWhereTheSceneCallsForIt) {
  const std::vector<std::string> base = {"--trap.enabled",
                                         "false",
                                         "--box.side",
                                         "20",
                                         "--species",
                                         "A,B",
                                         "--count",
                                         "30",
                                         "--tau",
                                         "inf",
                                         "--v",
                                         "0",
                                         "--contact.rods-collide",
                                         "false",
                                         "--placement",
                                         "overlapping"};
  auto without = scene_from(base);
  EXPECT_EQ(Sim(without).effect_names(), std::vector<std::string>{});
  auto args = base;
  args.insert(args.end(), {"--B.drift", "0.2"});
  Sim sim(scene_from(args));
  ASSERT_EQ(sim.effect_names(), std::vector<std::string>{"example-drift"});
  std::vector<abrods::Vec2d> r0;
  for (size_t i = 0; i < sim.rods().size(); ++i) r0.push_back(sim.unwrapped_position(int(i)));
  sim.run_for(1.0);
  for (size_t i = 0; i < sim.rods().size(); ++i) {
    const double dx = abrods::units::to_cm(sim.unwrapped_position(int(i)).x - r0[i].x);
    // 1e-4 cm: Box2D's float positions, 50 steps at up to 20 cm from the origin.
    EXPECT_NEAR(dx, sim.rods().species[i] == 1 ? 0.2 : 0.0, 1e-4) << "rod " << i;
  }
  EXPECT_NE(abrods::scene_ini(sim.scene()).find("drift = 0.2"), std::string::npos);
}

TEST(Styles, AnObserverInOneFileObservesOnItsTrigger) {
  std::remove("example_count.txt");
  Sim sim(scene_from({"--count", "20", "--output.example-count", "example_count.txt",
                      "--output.example-every", "0.1"}));
  sim.run_for(1.0);
  sim.finish();
  std::ifstream f("example_count.txt");
  long n = 0;
  f >> n;
  EXPECT_EQ(n, 10);
}
