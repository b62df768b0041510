// Initial positions and orientations of the rods (scene key `placement`).
#pragma once

namespace abrods {
class Sim;
// random: uniform, no overlaps (random sequential addition), none in the trap;
// lattice: aligned rows with random polarity, for dense starts;
// overlapping: uniform, overlaps allowed (Box2D pushes them apart).
// Throws SceneError when the rods cannot be placed.
void place_rods(Sim& sim);
}  // namespace abrods
