// Periodic boundaries for Box2D, which has none.
//
// A rod within a margin of an edge gets image ("ghost") bodies on the far
// sides: dynamic bodies of the same shape at position + shift. The rod's
// copies (the rod itself and its ghosts) share its mass and moment of
// inertia equally, and each ghost is tied to the rod by a motor joint with
// its anchors at the two centres and its offset the shift: a constraint on
// the relative velocity and turn rate, with no lever arm, which Box2D solves
// in every substep together with the contacts. So the copies move as one
// rigid rod of the rod's own mass, and a rod pressed from both sides of a
// seam is solved as one body (Gauss-Seidel), not as two halves whose
// responses are summed after the step.
//
// A contact filter keeps exactly one copy of every pair: real-real always,
// real i with a ghost of j only for i < j, never ghost-ghost. Ghosts collide
// with static bodies: those contacts are the trap's periodic images. Before
// each step the ghosts are put exactly onto the rod's images with its
// velocity (the joint's position correction only mends drift within a step).
//
// A rod whose centre leaves the box by more than kSlack swaps roles with its
// ghost on the other side. Box2D's contacts of the two bodies are then dropped
// and found again under the new roles (each pair must keep exactly one copy),
// so the rod starts that step without warm-started contact impulses: once
// every L / v (about 25 s at the default scene's speed) per rod.
#pragma once

#include <vector>

#include "engine/box2d_internal.h"

namespace abrods {

class PeriodicImages {
 public:
  static constexpr double kSlack = 1.0;  // internal units a centre may stray beyond an edge

  PeriodicImages(Engine::Impl& e, double margin);
  // Box2D's filter for rod pairs (thread-safe: reads shape tags only).
  static bool should_collide(b2ShapeId a, b2ShapeId b, void* context);
  // Before the integrator: images made or dropped, put onto the rod's images.
  void before_step();
  // After Box2D's step: rods whose centre left the box wrap.
  void after_step();
  // Each ghost of rod i: its body and its shift in box lengths.
  template <class F>
  void for_each_ghost(int rod, F f) const {
    for (const auto& g : ghosts_[size_t(rod)]) f(g.body, g.sx, g.sy);
  }
  size_t copies(int rod) const { return 1 + ghosts_[size_t(rod)].size(); }
  void resize(size_t rods) { ghosts_.resize(rods); }
  void clear();

 private:
  struct Ghost {
    b2BodyId body{};
    b2JointId joint{};
    int sx = 0, sy = 0;  // image shift in box lengths
  };
  bool near_edge(b2Vec2 c, double m) const;
  bool update_ghost_set(int rod, b2Vec2 c);
  void tie(int rod);  // joints and shared mass for the rod's current copies
  void wrap(int rod, int wx, int wy);
  void retag(b2BodyId b, bool ghost);

  Engine::Impl& e_;
  double lx_, ly_, margin_on_, margin_off_;
  std::vector<std::vector<Ghost>> ghosts_;
};

}  // namespace abrods
