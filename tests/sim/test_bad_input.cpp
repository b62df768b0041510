// Bad input: one line naming the flag or file and the valid range, exit 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "run_binary.h"

using abrods::testing::run_abrods;

namespace {

struct Case {
  const char* args;
  const char* must_name;  // the flag or file the message names
  const char* must_say;   // part of the valid range or reason
};

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, OneLineNamingTheFlagAndExitTwo) {
  const Case& c = GetParam();
  std::string args = c.args;
  if (args.find("--duration") == std::string::npos) args += " --duration 1";
  const auto r = run_abrods(args + " -q");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(c.must_name), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(c.must_say), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    Flags, BadInput,
    ::testing::Values(
        Case{"--v -1", "--v", "0 to 100 cm/s"}, Case{"--A.v -0.1", "--A.v", "0 to 100"},
        Case{"--v abc", "--v", "not a number"}, Case{"--tau 0", "--tau", "tau > 0"},
        Case{"--tau -3", "--tau", "tau > 0"}, Case{"--tau fast", "--tau", "not a number"},
        Case{"--trap.theta 0", "--trap.theta", "0 < theta < 180"},
        Case{"--trap.theta 180", "--trap.theta", "0 < theta < 180"},
        Case{"--trap.enabled false --count 10 --output.trap-flux true", "--output.trap-flux",
             "no trap"},
        Case{"--trap.enabled false --count 10 --output.plug-exchange true",
             "--output.plug-exchange", "no trap"},
        Case{"--trap.theta 200", "--trap.theta", "0 < theta < 180"},
        Case{"--trap.arm 6", "--trap.arm", "larger than the box"},
        Case{"--count 100000", "more rods than fit", "lower the count"},
        Case{"--dt 0", "--dt", "0 < dt <= 0.1"}, Case{"--dt -0.01", "--dt", "0 < dt <= 0.1"},
        Case{"--v 20", "--dt", "use dt <="}, Case{"--duration -5", "--duration", "0 to 1e7"},
        Case{"--config /nonexistent/scene.ini", "/nonexistent/scene.ini", "cannot open"},
        Case{"--bogus 1", "bogus", "unrecognised"},
        Case{"--box.type hexagon", "--box.type", "periodic | square | circle"},
        Case{"--box.side 0", "--box.side", "0.2 to 1000"},
        Case{"--count 10 --fill 1.2", "species A", "only one of"},
        Case{"--species A,B --B.shape round", "--B.shape",
             "tapered | bullet | stepped | rounded | rt"},
        Case{"--length 0.001", "--length", "0.01 to 10"},
        Case{"--contact.rod-rod-restitution 2", "--contact.rod-rod-restitution", "0 to 1"},
        Case{"--output.average-last 0", "--output.average-last", "0 < average-last <= 1"},
        Case{"--substeps 0", "--substeps", "1 to 256"},
        Case{"--species A,A", "--species", "names A twice"},
        Case{"--epsilon 0.5 --diffusion 1e-6 --export-lammps lmp_refused", "--export-lammps",
             "translational-diffusion, kick-noise, which the LAMMPS deck does not carry"},
        Case{"--seed -1", "--seed", "0 to 18446744073709551615"},
        Case{"--seed 1.5", "--seed", "whole number"},
        Case{"--dt 1e-12 --duration 1", "--dt", "more than 1e9"},
        Case{"--threads -1", "--threads", "0 to 64 (0 = the machine's cores, at most 64)"},
        Case{"--contact.hertz 500", "--contact.hertz", "Box2D's cap"},
        Case{"--contact.hertz soft", "--contact.hertz", "not a number"},
        Case{"--contact.push-speed 0", "--contact.push-speed", "0.01 to 1000 cm/s"},
        Case{"--engine.length-units 100", "--engine.length-units", "0.1 to 10"},
        Case{"--engine.turn-sweep 2", "--engine.turn-sweep", "0.001 to 1 cm, or off"},
        Case{"--dynamics inertial --momentum-time 1 --tau 1e-6 --duration 1 "
             "--engine.turn-sweep 0.001",
             "--engine.turn-sweep", "more than 4096"},
        Case{"--placement file", "--placement-file", "PATH"}));

TEST(BadInput, UnknownKeyInSceneFileNamesTheFile) {
  const std::string path = "bad_scene_unknown_key.ini";
  std::ofstream(path) << "v = 0.34\nwarp = 9\n";
  const auto r = run_abrods("--config " + path + " --duration 1 -q");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find(path), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("warp"), std::string::npos) << r.out;
  std::remove(path.c_str());
}

TEST(BadInput, OutOfRangeValueInSceneFile) {
  const std::string path = "bad_scene_range.ini";
  std::ofstream(path) << "[trap]\ntheta = 190\n";
  const auto r = run_abrods("--config " + path + " --duration 1 -q");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--trap.theta"), std::string::npos) << r.out;
  std::remove(path.c_str());
}

TEST(Output, UnwritablePathFailsWithoutPartialFile) {
  const auto r = run_abrods("--duration 1 -q --output.timeseries /nonexistent/dir/eta.csv");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("/nonexistent/dir/eta.csv"), std::string::npos) << r.out;
}

TEST(Output, InterruptedRunLeavesNoFiles) {
  const std::string csv = "interrupted.csv", xyz = "interrupted.xyz";
  std::remove(csv.c_str());
  std::remove(xyz.c_str());
  const std::string out =
      abrods::testing::interrupt_abrods("--duration 100000 -q --output.timeseries " + csv +
                                            " --output.snapshot " + xyz +
                                            " --output.gsd interrupted.gsd --output.gsd-every 1"
                                            " --output.snapshot-every 1",
                                        2, "ls interrupted.* 2>/dev/null | wc -l")
          .out;
  EXPECT_NE(out.find("rc=130"), std::string::npos) << out;
  EXPECT_NE(out.find("\n0\n"), std::string::npos) << "files left behind: " << out;
}

TEST(Output, HelpListsEveryFlagWithUnit) {
  const auto r = run_abrods("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* flag : {"--v", "--tau", "--dt", "--duration", "--seed", "--trap.theta",
                           "--box.side", "--fill", "--output.timeseries", "--trap.rest-speed"})
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
  EXPECT_NE(r.out.find("(cm/s)"), std::string::npos);
  // Defaults as a person writes them: 8.685, not 8.6850000000000005.
  EXPECT_NE(r.out.find("default 8.685"), std::string::npos);
  EXPECT_EQ(r.out.find("0000000"), std::string::npos);
  EXPECT_EQ(r.out.find("9999999"), std::string::npos);
}

}  // namespace
