// Spatial ordering of the rods' Box2D bodies (see spatial_order.cpp).
#pragma once

namespace abrods {
class Sim;
// Recreates every rod's body in Z-order (Morton) of its position, so that
// neighbours in space are neighbours in memory. Only before the first step:
// rods are renumbered, and no effect has seen them yet.
void order_rods_spatially(Sim& sim);
}  // namespace abrods
