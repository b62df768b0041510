// Scenes of independent rods (no contacts, no trap, no rotational diffusion
// unless asked), for testing one noise model at a time against its exact law.
#pragma once

#include <string>
#include <vector>

#include "scene_args.h"
#include "sim.h"

namespace abrods::testing {

inline Scene free_rods(int count, double dt, std::vector<std::string> extra) {
  std::vector<std::string> args = {"--trap.enabled",
                                   "false",
                                   "--box.side",
                                   "20",
                                   "--count",
                                   std::to_string(count),
                                   "--tau",
                                   "inf",
                                   "--dt",
                                   std::to_string(dt),
                                   "--contact.rods-collide",
                                   "false",
                                   "--placement",
                                   "overlapping",
                                   "--seed",
                                   "11"};
  args.insert(args.end(), extra.begin(), extra.end());
  return scene_from(args);
}

// Each rod's displacement along its own axis over one step, over dt (cm/s).
inline std::vector<double> step_axial_speeds(Sim& sim) {
  std::vector<Vec2d> p0, e0;
  for (size_t i = 0; i < sim.rods().size(); ++i) {
    p0.push_back(sim.unwrapped_position(int(i)));
    e0.push_back(sim.rods().axis(i));
  }
  sim.step();
  std::vector<double> v;
  for (size_t i = 0; i < p0.size(); ++i) {
    const Vec2d d = sim.unwrapped_position(int(i)) - p0[i];
    v.push_back(0.1 * double(d.x * e0[i].x + d.y * e0[i].y) / sim.dt());  // mm -> cm
  }
  return v;
}

}  // namespace abrods::testing
