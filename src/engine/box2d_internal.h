// What the engine's files share: the Box2D world and the rods' bodies. Only
// engine/*.cpp include this; nothing outside the engine sees a Box2D type.
#pragma once

#include <box2d/box2d.h>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "engine/engine.h"
#include "engine/task_pool.h"

namespace abrods {

// Who a shape belongs to, packed into its user data so that a filter call
// costs no lookup: the material, whether the body is a periodic image
// ("ghost") of rod `rod` rather than the rod itself.
struct ShapeTag {
  Material material = Material::Rod;
  bool ghost = false;
  int rod = -1;

  void* pack() const {
    // Box2D's user data is a pointer: the tag travels in its bits, so the
    // contact filter reads it without a lookup.
    return reinterpret_cast<void*>(  // NOLINT(performance-no-int-to-ptr)
        (static_cast<uintptr_t>(rod + 1) << 3) | (ghost ? 4u : 0u) |
        static_cast<uintptr_t>(material));
  }
  static ShapeTag unpack(const void* p) {
    const auto u = reinterpret_cast<uintptr_t>(p);
    return {static_cast<Material>(u & 3u), (u & 4u) != 0, static_cast<int>(u >> 3) - 1};
  }
  static ShapeTag of(b2ShapeId s) { return unpack(b2Shape_GetUserData(s)); }
};

// Collision categories: static geometry, rods. A rod's mask carries one of two
// spare bits, flipped to make Box2D drop and re-find a rod's contacts when its
// body changes role at a periodic wrap (b2Shape_SetFilter resets the proxy).
inline constexpr uint64_t kStaticBits = 0x1, kRodBits = 0x2, kParityBits = 0xC000;
inline constexpr uint64_t kParityStart = 0x4000;  // the parity bit a rod's mask starts with

class PeriodicImages;

struct Engine::Impl {
  explicit Impl(const EngineDef& def);
  ~Impl();

  b2BodyId create_body(const RodShape& shape, Vec2d position, double angle, ShapeTag tag,
                       bool damped) const;
  b2Transform pose(int rod) const { return b2Body_GetTransform(body[size_t(rod)]); }
  double continuous_angle(int rod, b2Rot q) const;
  template <class F>
  void each_copy(int rod, F f) const;
  // A rod's pieces as Box2D polygons, made once per shape.
  const std::vector<b2Polygon>& polygons(int rod) const { return polygons_of(shape[size_t(rod)]); }
  const std::vector<b2Polygon>& polygons_of(const RodShape* s) const;
  // Rod ids in the order of their bodies in Box2D's arrays: a pass that only
  // reads the bodies walks those arrays forwards instead of at random (at 1e5
  // rods each random lookup misses the cache). Made again after bodies change.
  const std::vector<int>& rods_in_body_order() const;

  EngineDef def;
  b2WorldId world{};
  std::unique_ptr<TaskPool> pool;
  std::vector<b2BodyId> body;          // per rod id
  std::vector<const RodShape*> shape;  // per rod id; owned by the caller, outlives the engine
  double reach = 0.0;                  // the largest radius among the rods' shapes
  double step_dt = 0.0;       // the Box2D step being taken: dt, or dt/k when a step is split
  std::vector<double> angle;  // continuous angle per rod
  std::vector<std::array<int, 2>> image;  // periodic images crossed per rod
  std::vector<double> mass, inertia;      // of the whole rod (its copies share them)
  std::vector<b2BodyId> statics;
  std::unique_ptr<PeriodicImages> periodic;
  mutable std::map<const RodShape*, std::vector<b2Polygon>> polygon_cache;
  // Velocities set by Engine::set_velocity, written into Box2D in body order
  // by flush_velocities() before anything reads them.
  struct PendingVelocity {
    b2Vec2 v{};
    float w = 0.0f;
    bool set = false;
  };
  std::vector<PendingVelocity> pending;
  bool any_pending = false;
  void flush_velocities();
  mutable std::vector<int> body_order;   // rods_in_body_order()
  mutable bool body_order_stale = true;  // set wherever body[] changes
};

// The convex pieces of a rod as Box2D polygons (throws if Box2D's hull
// rejects one: it merges points closer than its slop).
std::vector<b2Polygon> rod_polygons(const RodShape& shape);
b2Rot rot_of(double angle);
// The angle that turns q0 into q1, in (-pi, pi] (exact atan2, not Box2D's
// approximation).
double turn_between(b2Rot q0, b2Rot q1);

}  // namespace abrods
