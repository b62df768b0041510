// Spatial ordering of the rods' bodies in the engine (see spatial_order.cpp).
#pragma once

namespace abrods {
class Sim;
// Recreates every rod's body in Z-order (Morton) of its position, so that
// neighbours in space are neighbours in the engine's memory. Rod ids, and so
// every rod's random numbers and its place in the outputs, stay as they are.
void order_rods_spatially(Sim& sim);
}  // namespace abrods
