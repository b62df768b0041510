// The observables against states whose answer is known, and reproducibility.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "run_binary.h"
#include "scene_args.h"
#include "sim.h"
#include "units.h"

using abrods::InitialRod;
using abrods::Sim;
using abrods::testing::scene_from;

TEST(TrapEfficiency, CountsRodsAtRestInsideTheTrapOnly) {
  // Passive rods (v = 0, no noise) placed by hand: 6 in the trap, 3 outside.
  auto sc =
      scene_from({"--trap.theta", "60", "--v", "0", "--tau", "inf", "--output.sample-every", "1"});
  const double cx = 8.685 / 2, l = 4.5, half = M_PI / 6;
  const double apex_x = cx - 0.5 * l * std::cos(half);
  sc.initial_rods.clear();
  for (int k = 0; k < 6; ++k)  // along the bisector, well inside the arms
    sc.initial_rods.push_back(InitialRod{0, apex_x + 1.2 + 0.5 * k, cx, 0.0});
  for (int k = 0; k < 3; ++k)  // behind the apex
    sc.initial_rods.push_back(InitialRod{0, 0.5 + 0.6 * k, 1.0, M_PI / 2});
  Sim sim(sc);
  sim.run_for(3.0);
  const auto& rec = sim.recorder();
  const int eta = rec.column("eta"), in = rec.column("n_trap_A"), rest = rec.column("n_rest_A");
  ASSERT_GE(eta, 0);
  const auto& last = rec.rows().back();
  EXPECT_EQ(last[size_t(in)], 6.0);
  EXPECT_EQ(last[size_t(rest)], 6.0);
  const double a = sim.species()[0].shape.area;
  const double at =
      0.5 * abrods::units::to_internal(l) * abrods::units::to_internal(l) * std::sin(2 * half);
  EXPECT_NEAR(last[size_t(eta)], 6.0 * a / at, 1e-12);
  // The rod area is the tapered outline's: 4.5 mm x (1.1 + 0.35)/2 mm.
  EXPECT_NEAR(a, 4.5 * 0.725, 1e-9);
}

// One rod in a 60 deg trap, 2 cm from the apex on the bisector, swimming out of
// its mouth (L cos(30 deg) = 3.9 cm from the apex) at 0.34 cm/s.
abrods::Scene one_rod_leaving(std::vector<std::string> flags) {
  flags.insert(flags.end(), {"--trap.theta", "60", "--tau", "inf"});
  auto sc = scene_from(flags);
  const double cx = 8.685 / 2, l = 4.5, half = M_PI / 6;
  sc.initial_rods = {InitialRod{0, cx - 0.5 * l * std::cos(half) + 2.0, cx, 0.0}};
  return sc;
}

TEST(TrapEfficiency, MovingRodsInTheTrapAreNotAtRest) {
  Sim sim(one_rod_leaving({"--output.sample-every", "0.5"}));
  sim.run_for(1.0);
  const auto& rec = sim.recorder();
  const auto& last = rec.rows().back();
  EXPECT_EQ(last[size_t(rec.column("n_trap_A"))], 1.0);
  EXPECT_EQ(last[size_t(rec.column("n_rest_A"))], 0.0);
  EXPECT_EQ(last[size_t(rec.column("eta"))], 0.0);
  EXPECT_NEAR(last[size_t(rec.column("mean_speed"))], 0.34, 0.01);
}

TEST(TrapFlux, ARodSwimmingOutLeavesOnceAndNeverRests) {
  // Out after ~5.6 s.
  Sim sim(one_rod_leaving({"--output.sample-every", "1", "--output.trap-flux", "true"}));
  sim.run_for(10.0);
  const auto& rec = sim.recorder();
  const auto entered = size_t(rec.column("entered_A")), left = size_t(rec.column("left_A"));
  const auto joined = size_t(rec.column("joined_A")), released = size_t(rec.column("released_A"));
  double sum_entered = 0, sum_left = 0, left_at = 0;
  for (const auto& row : rec.rows()) {
    sum_entered += row[entered];
    sum_left += row[left];
    if (row[left] > 0) left_at = row[0];
  }
  EXPECT_EQ(sum_entered, 0.0);
  EXPECT_EQ(sum_left, 1.0);
  EXPECT_GE(left_at, 5.0);
  EXPECT_LE(left_at, 7.0);
  EXPECT_EQ(rec.rows().front()[joined], -1.0);  // no earlier sample: not measured
  EXPECT_EQ(rec.rows().back()[joined] + rec.rows().back()[released], 0.0);
}

TEST(TrapFlux, BalancesTheTrapsAndThePlugsCountsSampleBySample) {
  // Rods pouring into a narrow trap: between two samples the rods in the trap change by
  // entered - left and those at rest in it by joined - released, exactly.
  Sim sim(scene_from({"--trap.theta", "60", "--tau", "20", "--seed", "3", "--output.sample-every",
                      "2", "--output.trap-flux", "true"}));
  sim.run_for(120.0);
  const auto& rec = sim.recorder();
  const auto in = size_t(rec.column("n_trap_A")), rest = size_t(rec.column("n_rest_A"));
  const auto entered = size_t(rec.column("entered_A")), left = size_t(rec.column("left_A"));
  const auto joined = size_t(rec.column("joined_A")), released = size_t(rec.column("released_A"));
  const auto& rows = rec.rows();
  ASSERT_EQ(rows.size(), 60u);
  double moved = 0, rested = 0;
  for (size_t k = 1; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k][in] - rows[k - 1][in], rows[k][entered] - rows[k][left])
        << "t " << rows[k][0];
    EXPECT_EQ(rows[k][rest] - rows[k - 1][rest], rows[k][joined] - rows[k][released])
        << "t " << rows[k][0];
    moved += rows[k][entered];
    rested += rows[k][joined];
  }
  EXPECT_GT(moved, 20.0);  // the check saw traffic, and a plug forming
  EXPECT_GT(rows.back()[rest], 10.0);
  EXPECT_GT(rested, 10.0);
}

// held(t) - held(t - dt) = arrived - escaped, n_rest <= held <= n_trap, and,
// from the second sample on, an arrival is a rod that joined (became at rest)
// and an escape one that left the trap: so arrived <= joined, escaped <= left.
// Needs output.trap-flux and output.plug-exchange.
void expect_plug_exchange_balances(const abrods::Recorder& rec, double* arrivals, double* escapes) {
  const auto in = size_t(rec.column("n_trap_A")), rest = size_t(rec.column("n_rest_A"));
  const auto held = size_t(rec.column("held_A")), arrived = size_t(rec.column("arrived_A"));
  const auto escaped = size_t(rec.column("escaped_A")), left = size_t(rec.column("left_A"));
  const auto joined = size_t(rec.column("joined_A"));
  for (const char* c :
       {"n_trap_A", "n_rest_A", "held_A", "arrived_A", "escaped_A", "left_A", "joined_A"})
    ASSERT_GE(rec.column(c), 0) << c;
  const auto& rows = rec.rows();
  ASSERT_GT(rows.size(), 2u);
  EXPECT_EQ(rows[0][arrived], -1.0);  // no sample before the first: not measured
  EXPECT_EQ(rows[0][held], rows[0][rest]);
  *arrivals = *escapes = 0;
  for (size_t k = 1; k < rows.size(); ++k) {
    const auto& r = rows[k];
    EXPECT_EQ(r[held] - rows[k - 1][held], r[arrived] - r[escaped]) << "t " << r[0];
    EXPECT_LE(r[rest], r[held]) << "t " << r[0];
    EXPECT_LE(r[held], r[in]) << "t " << r[0];
    EXPECT_LE(r[escaped], r[left]) << "t " << r[0];
    EXPECT_LE(r[arrived], r[joined]) << "t " << r[0];
    *arrivals += r[arrived];
    *escapes += r[escaped];
  }
}

TEST(PlugExchange, ARodSwimmingThroughIsNeverHeld) {
  Sim sim(one_rod_leaving({"--output.sample-every", "1", "--output.plug-exchange", "true"}));
  sim.run_for(10.0);
  const auto& rec = sim.recorder();
  const auto held = size_t(rec.column("held_A")), escaped = size_t(rec.column("escaped_A"));
  for (const auto& row : rec.rows()) {
    EXPECT_EQ(row[held], 0.0) << "t " << row[0];
    EXPECT_LE(row[escaped], 0.0) << "t " << row[0];  // -1 at the first sample
  }
}

TEST(PlugExchange, BalancesAndIgnoresTheRestSpeedFlicker) {
  // A narrow trap filling: the plug's rods flicker about the rest speed (joined
  // counts them again and again), while arrivals count each rod once per visit.
  Sim sim(scene_from({"--trap.theta", "60", "--tau", "20", "--seed", "3", "--output.sample-every",
                      "2", "--output.trap-flux", "true", "--output.plug-exchange", "true"}));
  sim.run_for(120.0);
  const auto& rec = sim.recorder();
  double arrivals = 0, escapes = 0, joins = 0;
  expect_plug_exchange_balances(rec, &arrivals, &escapes);
  for (size_t k = 1; k < rec.rows().size(); ++k)
    joins += rec.rows()[k][size_t(rec.column("joined_A"))];
  EXPECT_GT(rec.rows().back()[size_t(rec.column("held_A"))], 10.0);
  EXPECT_GT(arrivals, 10.0);
  EXPECT_LT(arrivals, joins);
}

TEST(PlugExchange, AWideTrapsRodsEscape) {
  // Above the threshold (140 deg, short persistence) held rods leave again.
  Sim sim(scene_from({"--trap.theta", "140", "--tau", "0.5", "--seed", "2", "--output.sample-every",
                      "2", "--output.trap-flux", "true", "--output.plug-exchange", "true"}));
  sim.run_for(120.0);
  double arrivals = 0, escapes = 0;
  expect_plug_exchange_balances(sim.recorder(), &arrivals, &escapes);
  EXPECT_GT(arrivals, 0.0);
  EXPECT_GT(escapes, 0.0);
}

TEST(TrapGeometry, DistanceOutsideIsToTheNearestEdge) {
  Sim sim(scene_from({"--trap.theta", "60", "--count", "10"}));
  const abrods::TrapGeometry& t = *sim.trap();
  const abrods::Vec2d a = t.apex, u = t.axis;
  const double d = 0.3 * t.arm, mouth = t.arm * std::cos(t.half_angle);
  EXPECT_EQ(t.distance_outside({a.x + 0.5 * mouth * u.x, a.y + 0.5 * mouth * u.y}), 0.0);
  // Behind the apex, along the axis: the apex is the nearest point.
  EXPECT_NEAR(t.distance_outside({a.x - d * u.x, a.y - d * u.y}), d, 1e-12 * t.arm);
  // Beyond the mouth, along the axis: the segment joining the tips.
  EXPECT_NEAR(t.distance_outside({a.x + (mouth + d) * u.x, a.y + (mouth + d) * u.y}), d,
              1e-12 * t.arm);
  // Off an arm's middle, along its outward normal.
  const double c = std::cos(t.half_angle), s = std::sin(t.half_angle);
  const abrods::Vec2d mid{a.x + 0.5 * t.arm * (u.x * c - u.y * s),
                          a.y + 0.5 * t.arm * (u.y * c + u.x * s)};
  const abrods::Vec2d out{-(u.y * c + u.x * s), u.x * c - u.y * s};  // the arm turned by +90 deg
  const double n = std::hypot(out.x, out.y);
  EXPECT_NEAR(t.distance_outside({mid.x + d * out.x / n, mid.y + d * out.y / n}), d, 1e-9 * t.arm);
}

TEST(PlugExchange, AMarginKeepsRodsHeldAndStillBalances) {
  // The same run (observables do not touch the dynamics) counted with and without a margin.
  auto run = [](const char* margin) {
    Sim sim(scene_from({"--trap.theta", "140", "--tau", "0.5", "--seed", "2",
                        "--output.sample-every", "2", "--output.plug-exchange", "true",
                        "--output.plug-exchange-margin", margin}));
    sim.run_for(120.0);
    const auto& rec = sim.recorder();
    const auto held = size_t(rec.column("held_A")), arrived = size_t(rec.column("arrived_A"));
    const auto escaped = size_t(rec.column("escaped_A")), rest = size_t(rec.column("n_rest_A"));
    double arrivals = 0;
    const auto& rows = rec.rows();
    for (size_t k = 1; k < rows.size(); ++k) {
      EXPECT_EQ(rows[k][held] - rows[k - 1][held], rows[k][arrived] - rows[k][escaped]);
      EXPECT_LE(rows[k][rest], rows[k][held]);
      arrivals += rows[k][arrived];
    }
    return std::pair{arrivals, rows.back()[held]};
  };
  const auto [a0, h0] = run("0");
  const auto [am, hm] = run("0.45");
  EXPECT_GT(a0, 0.0);
  EXPECT_LE(am, a0);  // a rod joins only by coming to rest, and fewer are free to
  EXPECT_GE(hm, h0);
}

TEST(Reproducibility, SameSeedSameRunOtherSeedOtherRun) {
  auto run = [](const char* seed) {
    Sim sim(scene_from({"--seed", seed, "--tau", "2", "--duration", "10"}));
    sim.run_for(10.0);
    std::vector<double> state;
    for (size_t i = 0; i < sim.rods().size(); ++i) {
      state.push_back(sim.rods().position[i].x);
      state.push_back(sim.rods().angle[i]);
    }
    return state;
  };
  const auto a = run("5"), b = run("5"), c = run("6");
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

// Box2D v3's step is deterministic for any worker count, and the rods'
// noise is keyed by rod and step: one thread and two give the same run, bit
// for bit, including across periodic seams and in the jammed trap.
TEST(Reproducibility, OneThreadAndTwoGiveTheSameRun) {
  auto run = [](const char* threads) {
    Sim sim(scene_from({"--seed", "3", "--tau", "20", "--threads", threads}));
    sim.run_for(20.0);
    std::vector<double> state;
    for (size_t i = 0; i < sim.rods().size(); ++i) {
      state.push_back(sim.rods().position[i].x);
      state.push_back(sim.rods().position[i].y);
      state.push_back(sim.rods().angle[i]);
    }
    return state;
  };
  EXPECT_EQ(run("1"), run("2"));
}

TEST(Effects, OnlyWhatTheSceneNames) {
  // The default scene: no walls, no translational noise, no snapshots.
  Sim plain(scene_from({}));
  const auto names = plain.effect_names();
  auto has = [&](const std::vector<std::string>& v, const char* n) {
    return std::find(v.begin(), v.end(), n) != v.end();
  };
  EXPECT_TRUE(has(names, "trap"));
  plain.run_for(1.0);
  EXPECT_GT(plain.engine().image_bodies(), 0u) << "periodic images near the seams";
  EXPECT_TRUE(has(names, "propulsion"));
  EXPECT_TRUE(has(names, "rotational-diffusion"));
  EXPECT_FALSE(has(names, "translational-diffusion"));
  EXPECT_FALSE(has(names, "square-wall"));
  EXPECT_FALSE(has(names, "snapshots"));
  Sim walled(scene_from({"--box.type", "square", "--tau", "inf", "--diffusion", "1e-5"}));
  const auto w = walled.effect_names();
  EXPECT_TRUE(has(w, "square-wall"));
  EXPECT_TRUE(has(w, "translational-diffusion"));
  EXPECT_FALSE(has(w, "rotational-diffusion"));
  walled.run_for(1.0);
  EXPECT_EQ(walled.engine().image_bodies(), 0u) << "a walled box makes no periodic images";
}

TEST(RodShapes, AreasOfTheOutlines) {
  // Tapered: l (w + t) / 2; bullet: l w s + l (1 - s) (w + t) / 2; stepped: l (s w + (1 - s) t).
  auto area = [](const char* kind) {
    Sim sim(scene_from({"--trap.enabled", "false", "--count", "1", "--shape", kind, "--step", "0.6",
                        "--box.side", "2"}));
    return sim.species()[0].shape.area;
  };
  EXPECT_NEAR(area("tapered"), 4.5 * (1.1 + 0.35) / 2, 1e-9);
  EXPECT_NEAR(area("bullet"), 4.5 * 1.1 * 0.6 + 4.5 * 0.4 * (1.1 + 0.35) / 2, 1e-9);
  EXPECT_NEAR(area("stepped"), 4.5 * (0.6 * 1.1 + 0.4 * 0.35), 1e-9);
  // Rounded: the hull of the shrinking discs is its core polygon widened by
  // the tip radius r, of area A_core + P_core r + pi r^2 (Steiner). The core:
  // the rear arc (radius 0.55 - r, five points) and the front centre.
  const double r = 0.175, rr = 0.55 - r;
  std::vector<abrods::Vec2d> core;
  for (int k = 0; k < 5; ++k) {
    const double phi = M_PI / 2 + M_PI * k / 4;
    core.push_back({-2.25 + 0.55 + rr * std::cos(phi), rr * std::sin(phi)});
  }
  core.push_back({2.25 - r, 0.0});
  double a_core = 0.0, perimeter = 0.0;
  for (size_t k = 0; k < core.size(); ++k) {
    const auto& u = core[k];
    const auto& w = core[(k + 1) % core.size()];
    a_core += 0.5 * (u.x * w.y - w.x * u.y);
    perimeter += std::hypot(w.x - u.x, w.y - u.y);
  }
  EXPECT_NEAR(area("rounded"), a_core + perimeter * r + M_PI * r * r, 1e-9);
}

TEST(Report, ARunWithoutSamplesInItsWindowSaysSo) {
  // 0.5 s at one sample per second: the averaging window (the last half) holds
  // none, and "eta = 0" would read as a measured empty trap.
  const auto r = abrods::testing::run_abrods("-q --duration 0.5 --output.average-last 0.5");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("eta: no samples over t >= 0.25 s"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("eta = "), std::string::npos) << r.out;
}
