// Periodic boundaries for Box2D, which has none.
//
// A rod within a margin of an edge gets image ("ghost") bodies on the far
// sides: dynamic bodies of the same shape at position + shift, put exactly
// onto the rod's images with its velocity before each step. Box2D finds and
// solves contacts across the seam as ordinary contacts, the ghost standing
// in for the rod. A contact filter keeps exactly one copy of every pair:
// real-real always, real i with a ghost of j only for i < j, never
// ghost-ghost. Ghosts collide with static bodies: those contacts are the
// trap's periodic images. Two regimes, chosen for each rod at each step:
//
// - Touching through one copy only (every pair collision across a seam, and
//   most contacts): each copy has the rod's full mass, and after the step
//   what the solver did to the ghost (its change of velocity and its
//   displacement beyond free flight) is added to the rod. Exact: the ghost
//   moved as the rod would have, up to float rounding.
// - Touching through two copies at once (a rod pressed from both sides of a
//   seam): the copies share the rod's mass and moment of inertia equally and
//   each ghost is tied to the rod by a motor joint with its anchors at the
//   two centres and its offset the shift, a constraint on the relative
//   velocity and turn rate with no lever arm that Box2D solves in every
//   substep together with the contacts. The copies then move as one rigid
//   rod of the rod's mass, solved with its contacts on both sides at once
//   (summing two separately solved halves instead lets jammed rods overlap
//   ten times deeper at the seams).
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

  // reach: the largest distance from a rod's centre to its outline; skin:
  // what else a touch across a seam may bridge (Box2D's speculative distance
  // and AABB margin, two steps' motion).
  PeriodicImages(Engine::Impl& e, double reach, double skin);
  // Box2D's filter for rod pairs (thread-safe: reads shape tags only).
  static bool should_collide(b2ShapeId a, b2ShapeId b, void* context);
  // Before the integrator: images made or dropped, tied or untied, put onto
  // the rod's images.
  void before_step();
  // Just before Box2D's step: the free flight the merge compares against.
  void snapshot();
  // After Box2D's step: untied ghosts merged into their rods, wraps.
  void after_step();
  // Each ghost of rod i: its body and its shift in box lengths.
  template <class F>
  void for_each_ghost(int rod, F f) const {
    for (const auto& g : ghosts_[size_t(rod)]) f(g.body, g.sx, g.sy);
  }
  // How many copies share an impulse on the rod (1 unless tied).
  size_t copies(int rod) const { return tied_[size_t(rod)] ? 1 + ghosts_[size_t(rod)].size() : 1; }
  bool tied(int rod) const { return tied_[size_t(rod)] != 0; }
  size_t ghost_count() const;
  void resize(size_t rods) {
    ghosts_.resize(rods);
    tied_.resize(rods, 0);
  }
  void clear();

 private:
  struct Ghost {
    b2BodyId body{};
    b2JointId joint{};
    int sx = 0, sy = 0;  // image shift in box lengths
    b2Vec2 c0{};         // before the step: centre, rotation, velocities
    b2Rot q0{};
    b2Vec2 v0{};
    float w0 = 0.0f;
  };
  bool near_edge(b2Vec2 c, double m) const;
  bool update_ghost_set(int i, b2Vec2 c);
  bool touches_through_two(int i) const;
  void tie(int i);    // joints and shared mass for the rod's current copies
  void untie(int i);  // no joints, full mass on every copy
  void merge(int i);
  void wrap(int i, int wx, int wy);
  void retag(b2BodyId b, bool ghost);

  Engine::Impl& e_;
  double lx_, ly_, margin_on_, margin_off_;  // of a rod's centre from an edge
  std::vector<std::vector<Ghost>> ghosts_;
  std::vector<char> tied_;
  std::vector<b2Transform> pose_;  // per rod, read in body order before the rod-order pass
};

}  // namespace abrods
