// Turning a rod by a given angle within one step, shared by every effect that
// rotates rods (rotational diffusion, kicks, tumbles).
//
// Overdamped: the turn da is given to Box2D as an angular velocity da/dt, so
// that contacts can resist it (a jammed rod cannot rotate through its
// neighbours). Box2D caps a step's rotation at pi/2; a turn beyond kSolverTurn
// is instead applied directly to the orientation before the step, so that the
// orientation statistics stay exact and nothing is silently clipped. Such a
// jump is not taken when the turned rod would overlap the trap or a wall,
// which would otherwise push it out on the far side: a wall blocks the turn,
// as it blocks a turn through the solver.
//
// Inertial: an angular impulse I gamma da against the angular damping
// gamma = 1/tau_m, which turns the rod by da once the damping has acted.
#pragma once

#include <box2d/box2d.h>

namespace abrods {

class Sim;

// gamma: 1/tau_m in inertial dynamics, 0 for overdamped.
void turn_rod(Sim& sim, b2Body* body, double da, double gamma);

}  // namespace abrods
