#include "integrator.h"

#include <cmath>

#include "engine/engine.h"
#include "sim.h"
#include "units.h"

namespace abrods {
namespace {
constexpr double kSolverTurn = 0.25 * units::kPi;
}

void Integrator::apply(const Sim& sim, const Rods& rods, Engine& engine) const {
  for (size_t i = 0; i < rods.size(); ++i) {
    const RodPush& p = rods.push[i];
    const Vec2d v = p.axial * rods.axis(i) + p.velocity;
    const int rod = int(i);
    if (inertial_) {
      if (v.x != 0.0 || v.y != 0.0 || p.turn != 0.0)
        engine.apply_impulse(rod, (engine.mass(rod) * gamma_ * dt_) * v,
                             engine.inertia(rod) * gamma_ * p.turn);
      continue;
    }
    if (std::fabs(p.turn) <= kSolverTurn) {
      engine.set_velocity(rod, v, p.turn / dt_);
      continue;
    }
    engine.set_velocity(rod, v, 0.0);
    const double a = rods.angle[i] + p.turn;
    const bool rods_block = sim.scene().contact.rods_collide;
    if (!engine.overlaps(sim.shape_of(rod), rods.position[i], a, rods_block, rod))
      engine.set_angle(rod, a);
  }
}

}  // namespace abrods
