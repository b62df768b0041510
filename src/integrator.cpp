#include "integrator.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/engine.h"
#include "keys/catalog.h"
#include "sim.h"
#include "units.h"

namespace abrods {

KeyGroup dynamics_keys() {
  KeyGroup g("Dynamics", "integrator.cpp");
  g.keys = {
      Key::choice("dynamics", {"overdamped", "inertial"}, "overdamped",
                  "overdamped: contacts leave no momentum; inertial: rods carry momentum, "
                  "damped in momentum-time")
          .to(&Scene::dynamics),
      Key::number("momentum-time", "s", "0.05", "inertial: momentum relaxation time tau_m")
          .range(0.0, 1e3)
          .to(&Scene::momentum_time),
  };
  g.check = [](const Scene& sc) {
    if (sc.dynamics == Dynamics::kInertial && sc.momentum_time < sc.dt) {
      std::ostringstream os;
      os << "--momentum-time = " << sc.momentum_time << " is out of range: dt (" << sc.dt
         << " s) to 1000 s";
      scene_fail(os.str());
    }
  };
  return g;
}
namespace {
constexpr double kSolverTurn = 0.25 * units::kPi;
// More parts than this is a scene no split can save (a turn of metres per
// step): refused rather than left to run for ever.
constexpr double kMostParts = 4096.0;
}  // namespace

int Integrator::split(const Sim& sim, const Rods& rods) const {
  const double limit = units::to_internal(sim.scene().turn_sweep);
  // Without anything to touch there is no contact to miss.
  if (limit <= 0.0 || (!sim.scene().contact.rods_collide && sim.statics().empty())) return 1;
  double sweep = 0.0;
  for (size_t i = 0; i < rods.size(); ++i) {
    // Overdamped: the solver's turn (a larger one is applied directly).
    // Inertial: the turn the rod's spin and the angular impulse make this step.
    double turn = std::fabs(rods.push[i].turn);
    if (inertial_)
      turn = std::fabs(rods.omega[i] * dt_) + gamma_ * dt_ * turn;
    else if (turn > kSolverTurn)
      continue;
    sweep = std::max(sweep, turn * sim.shape_of(int(i)).radius);
  }
  if (!std::isfinite(sweep)) {
    throw SceneError(
        "a rod's turn or spin became non-finite: the run cannot continue (check --dt, "
        "--momentum-time and the noise keys for extreme values)");
  }
  const double parts = std::ceil(sweep / limit);
  if (!(parts <= kMostParts)) {
    std::ostringstream os;
    os << "a rod's turn in one step sweeps " << units::to_cm(sweep) << " cm, more than "
       << kMostParts << " x --engine.turn-sweep (" << sim.scene().turn_sweep
       << " cm): raise --engine.turn-sweep (0.001 to 1 cm, or off) or lower --dt";
    throw SceneError(os.str());
  }
  return std::max(1, int(parts));
}

void Integrator::apply(const Sim& sim, const Rods& rods, Engine& engine, int part, int split) {
  // Every part drives along the axis the rod had at the step's start, as an
  // unsplit step does: along the axis of each part, a free rod would follow
  // a smoother path than the scheme whose statistics are exact (its MSD
  // ~0.2 % high where steps split in two or three).
  if (split > 1 && part == 0) {
    start_axis_.resize(rods.size());
    for (size_t i = 0; i < rods.size(); ++i) start_axis_[i] = rods.axis(i);
  }
  for (size_t i = 0; i < rods.size(); ++i) {
    const RodPush& p = rods.push[i];
    const Vec2d v = p.axial * (split > 1 ? start_axis_[i] : rods.axis(i)) + p.velocity;
    const int rod = int(i);
    if (inertial_) {
      if (v.x != 0.0 || v.y != 0.0 || p.turn != 0.0)
        engine.apply_impulse(rod, (engine.mass(rod) * gamma_ * dt_ / split) * v,
                             engine.inertia(rod) * gamma_ * p.turn / split);
      continue;
    }
    if (std::fabs(p.turn) <= kSolverTurn) {
      engine.set_velocity(rod, v, p.turn / dt_);
      continue;
    }
    engine.set_velocity(rod, v, 0.0);
    if (part > 0) continue;  // the direct turn is taken once, before the first part
    const double a = rods.angle[i] + p.turn;
    const bool rods_block = sim.scene().contact.rods_collide;
    if (!engine.overlaps(sim.shape_of(rod), rods.position[i], a, rods_block, rod))
      engine.set_angle(rod, a);
  }
}

}  // namespace abrods
