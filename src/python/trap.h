// abrods.Trap: the simulator's own trap geometry (TrapGeometry, src/sim.h) in
// cm, asked point by point from numpy, so that no script derives the triangle
// again.
#pragma once

#include <pybind11/pybind11.h>

namespace abrods {
class Sim;
}

namespace abrods::python {

void bind_trap(pybind11::module_& m);
// The simulation's trap as an abrods.Trap; None when the scene has none.
pybind11::object trap_of(const Sim& sim);

}  // namespace abrods::python
