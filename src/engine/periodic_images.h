// Periodic boundaries for Box2D, which has none.
//
// A rod within a margin of an edge gets an image ("ghost") body on the far
// side: a dynamic body with the same shape and mass at position + shift and
// with the rod's velocity. Box2D finds and solves contacts across the seam as
// ordinary contacts, the ghost standing in for the rod. After the step, what
// the solver did to each ghost (its change of velocity and its displacement
// beyond free flight) is added to the rod itself, and the ghosts are put back
// onto the rod's images before the next step. A contact filter keeps exactly
// one copy of every pair: real-real always, real i with a ghost of j only for
// i < j, never ghost-ghost. Ghosts do collide with static bodies: those
// contacts are the trap's periodic images.
//
// For a rod that touches others through one image at a time (every pair
// collision, and most contacts) this is the interior dynamics exactly, up to
// float rounding. A rod touching through two images at once has its two sets
// of contacts solved separately within the step and their effects summed (a
// Jacobi coupling between images instead of Box2D's Gauss-Seidel): momentum
// is still conserved exactly, the iteration differs.
//
// A rod whose centre leaves the box swaps roles with its ghost on the other
// side. Box2D's contacts of the two bodies are then dropped and found again
// under the new roles (each pair must keep exactly one copy), so the rod
// starts that step without warm-started contact impulses: once every L / v
// (about 25 s at the default scene's speed) per rod.
#pragma once

#include <vector>

#include "engine/box2d_internal.h"

namespace abrods {

class PeriodicImages {
 public:
  PeriodicImages(Engine::Impl& e, double margin);
  // Box2D's filter for rod pairs (thread-safe: reads shape tags only).
  static bool should_collide(b2ShapeId a, b2ShapeId b, void* context);
  void before_step();
  void after_step();
  // Each ghost of rod i: its body and its shift in box lengths.
  template <class F>
  void for_each_ghost(int rod, F f) const {
    for (const auto& g : ghosts_[size_t(rod)]) f(g.body, g.sx, g.sy);
  }
  void resize(size_t rods) { ghosts_.resize(rods); }
  void clear();

 private:
  struct Ghost {
    b2BodyId body{};
    int sx = 0, sy = 0;  // image shift in box lengths
    b2Vec2 c0{};         // centre before the step
    b2Rot q0{};
    b2Vec2 v_pre{};  // the rod's velocity before the step
    float w_pre = 0.0f;
  };
  bool near_edge(b2Vec2 c, double m) const;
  void update_ghost_set(int rod, b2Vec2 c);
  void merge(int rod);
  void wrap(int rod, int wx, int wy);
  void retag(b2BodyId b, bool ghost);

  Engine::Impl& e_;
  double lx_, ly_, margin_on_, margin_off_;
  std::vector<std::vector<Ghost>> ghosts_;
  float h_;
  int parity_flips_ = 0;
};

}  // namespace abrods
