// The engine on Box2D v3.1: one world, one dynamic body per rod, static
// bodies for the trap and walls, Box2D's soft step with substeps.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "engine/box2d_internal.h"
#include "engine/periodic_images.h"
#include "units.h"

namespace abrods {
namespace {

// Per-pair materials: a rod's friction (restitution) with a rod is the rods'
// value; against the trap or a wall it is that surface's value, not a mix.
float mix_material(float a, int material_a, float b, int material_b) {
  if (material_a == int(Material::Rod) && material_b == int(Material::Rod)) return a;
  return material_a == int(Material::Rod) ? b : a;
}

void* enqueue_task(b2TaskCallback* task, int count, int min_range, void* task_context, void* pool) {
  return static_cast<TaskPool*>(pool)->enqueue(task, count, min_range, task_context);
}

void finish_task(void* task, void* pool) { static_cast<TaskPool*>(pool)->finish(task); }

uint64_t rod_mask(bool rods_collide) {
  return (rods_collide ? (kStaticBits | kRodBits) : kStaticBits) | kParityStart;
}

// A surface of material m: its friction and restitution, and its id for the
// mixing callbacks.
b2SurfaceMaterial surface(const EngineDef& def, Material m) {
  b2SurfaceMaterial s = b2DefaultSurfaceMaterial();
  s.friction = float(def.friction[int(m)]);
  s.restitution = float(def.restitution[int(m)]);
  s.userMaterialId = int(m);
  return s;
}

}  // namespace

b2Rot rot_of(double angle) { return b2Rot{float(std::cos(angle)), float(std::sin(angle))}; }

double turn_between(b2Rot q0, b2Rot q1) {
  return std::atan2(double(q0.c) * q1.s - double(q0.s) * q1.c,
                    double(q0.c) * q1.c + double(q0.s) * q1.s);
}

std::vector<b2Polygon> rod_polygons(const RodShape& shape) {
  std::vector<b2Polygon> out;
  for (const auto& piece : shape.pieces) {
    b2Vec2 v[B2_MAX_POLYGON_VERTICES];
    if (piece.size() > size_t(B2_MAX_POLYGON_VERTICES))
      throw std::invalid_argument("rod outline piece has too many vertices for Box2D");
    for (size_t k = 0; k < piece.size(); ++k) v[k] = {float(piece[k].x), float(piece[k].y)};
    const b2Hull hull = b2ComputeHull(v, int(piece.size()));
    if (hull.count != int(piece.size()))
      throw std::invalid_argument(
          "Box2D's hull rejects the rod outline (corners closer than its slop; "
          "lower --engine.length-units or widen the rod)");
    out.push_back(b2MakePolygon(&hull, float(shape.rounding)));
  }
  return out;
}

Engine::Impl::Impl(const EngineDef& d) : def(d) {
  // Box2D's tolerances (slop, speculative distance, AABB margin) are global
  // and scale with this; set again before every step (engine.h).
  b2SetLengthUnitsPerMeter(float(def.length_units));
  b2WorldDef wd = b2DefaultWorldDef();
  wd.gravity = {0.0f, 0.0f};
  wd.enableSleep = false;
  wd.enableContinuous = def.continuous;
  wd.contactHertz = float(def.contact_hertz);
  wd.contactDampingRatio = float(def.damping_ratio);
  wd.maxContactPushSpeed = float(def.push_speed);
  wd.restitutionThreshold = float(def.restitution_threshold);
  wd.maximumLinearSpeed = 1.0e5f;
  wd.frictionCallback = mix_material;
  wd.restitutionCallback = mix_material;
  if (def.threads > 1) {
    pool = std::make_unique<TaskPool>(def.threads);
    wd.workerCount = def.threads;
    wd.enqueueTask = enqueue_task;
    wd.finishTask = finish_task;
    wd.userTaskContext = pool.get();
  }
  world = b2CreateWorld(&wd);
}

Engine::Impl::~Impl() {
  periodic.reset();
  b2DestroyWorld(world);
}

const std::vector<b2Polygon>& Engine::Impl::polygons_of(const RodShape* s) const {
  auto it = polygon_cache.find(s);
  if (it == polygon_cache.end()) it = polygon_cache.emplace(s, rod_polygons(*s)).first;
  return it->second;
}

const std::vector<int>& Engine::Impl::rods_in_body_order() const {
  if (body_order_stale || body_order.size() != body.size()) {
    body_order.resize(body.size());
    for (size_t i = 0; i < body.size(); ++i) body_order[i] = int(i);
    std::sort(body_order.begin(), body_order.end(),
              [&](int a, int b) { return body[size_t(a)].index1 < body[size_t(b)].index1; });
    body_order_stale = false;
  }
  return body_order;
}

double Engine::Impl::continuous_angle(int rod, b2Rot q) const {
  const double prev = angle[size_t(rod)];
  const double a = std::atan2(double(q.s), double(q.c));
  return prev + std::remainder(a - prev, 2.0 * units::kPi);
}

b2BodyId Engine::Impl::create_body(const RodShape& s, Vec2d p, double a, ShapeTag tag,
                                   bool damped) const {
  b2BodyDef bd = b2DefaultBodyDef();
  bd.type = b2_dynamicBody;
  bd.position = {float(p.x), float(p.y)};
  bd.rotation = rot_of(a);
  bd.enableSleep = false;
  if (damped && def.momentum_time > 0.0) {
    bd.linearDamping = float(1.0 / def.momentum_time);
    bd.angularDamping = float(1.0 / def.momentum_time);
  }
  const b2BodyId b = b2CreateBody(world, &bd);
  b2ShapeDef sd = b2DefaultShapeDef();
  sd.density = 1.0f;
  sd.material = surface(def, Material::Rod);
  sd.filter.categoryBits = kRodBits;
  sd.filter.maskBits = rod_mask(def.rods_collide);
  sd.userData = tag.pack();
  sd.enableContactEvents = false;  // nothing reads Box2D's contact events
  for (const b2Polygon& poly : polygons_of(&s)) b2CreatePolygonShape(b, &sd, &poly);
  return b;
}

Engine::Engine(const EngineDef& def) : def_(def), impl_(std::make_unique<Impl>(def)) {}

Engine::~Engine() = default;

std::string Engine::version() {
  const b2Version v = b2GetVersion();
  char buf[64];
  std::snprintf(buf, sizeof buf, "Box2D %d.%d.%d (%s)", v.major, v.minor, v.revision,
                ABRODS_BOX2D_SIMD);
  return buf;
}

void Engine::add_static(const StaticShape& s) {
  b2BodyDef bd = b2DefaultBodyDef();
  bd.type = b2_staticBody;
  const b2BodyId body = b2CreateBody(impl_->world, &bd);
  std::vector<b2Vec2> v;
  for (const Vec2d& p : s.points) v.push_back({float(p.x), float(p.y)});
  if (s.loop) {
    const b2SurfaceMaterial mat = surface(def_, s.material);
    b2ChainDef cd = b2DefaultChainDef();
    // Box2D v3 chains collide on the right of each edge: walk the loop the
    // other way round.
    std::vector<b2Vec2> r(v.rbegin(), v.rend());
    cd.points = r.data();
    cd.count = int(r.size());
    cd.isLoop = true;
    cd.materials = &mat;
    cd.materialCount = 1;
    cd.filter.categoryBits = kStaticBits;
    cd.userData = ShapeTag{s.material, false, -1}.pack();
    b2CreateChain(body, &cd);
  } else {
    const b2Hull hull = b2ComputeHull(v.data(), int(v.size()));
    if (hull.count == 0) throw std::invalid_argument("static outline is not a convex polygon");
    const b2Polygon poly = b2MakePolygon(&hull, 0.0f);
    b2ShapeDef sd = b2DefaultShapeDef();
    sd.material = surface(def_, s.material);
    sd.filter.categoryBits = kStaticBits;
    sd.userData = ShapeTag{s.material, false, -1}.pack();
    sd.enableContactEvents = false;
    b2CreatePolygonShape(body, &sd, &poly);
  }
  impl_->statics.push_back(body);
}

void Engine::add_rod(const RodShape& shape, Vec2d p, double a) {
  Impl& e = *impl_;
  const int id = int(e.body.size());
  e.shape.push_back(&shape);
  e.reach = std::max(e.reach, shape.radius);
  e.angle.push_back(a);
  e.image.push_back({0, 0});
  e.body.push_back(e.create_body(shape, p, a, ShapeTag{Material::Rod, false, id}, true));
  e.body_order_stale = true;
  e.mass.push_back(b2Body_GetMass(e.body.back()));
  e.inertia.push_back(b2Body_GetRotationalInertia(e.body.back()));
}

void Engine::recreate_rods(const std::vector<int>& order) {
  Impl& e = *impl_;
  if (e.periodic) e.periodic->clear();
  std::vector<b2Transform> xf(e.body.size());
  for (size_t i = 0; i < e.body.size(); ++i) {
    xf[i] = b2Body_GetTransform(e.body[i]);
    b2DestroyBody(e.body[i]);
  }
  for (int i : order) {
    const b2Vec2 p = xf[size_t(i)].p;
    e.body[size_t(i)] = e.create_body(*e.shape[size_t(i)], {p.x, p.y}, e.angle[size_t(i)],
                                      ShapeTag{Material::Rod, false, i}, true);
  }
  e.body_order_stale = true;
}

void Engine::restore(int rod, Vec2d v, double omega, std::array<int, 2> image) {
  Impl& e = *impl_;
  e.flush_velocities();
  e.image[size_t(rod)] = image;
  b2Body_SetLinearVelocity(e.body[size_t(rod)], {float(v.x), float(v.y)});
  b2Body_SetAngularVelocity(e.body[size_t(rod)], float(omega));
}

void Engine::read(Rods& rods) const {
  const Impl& e = *impl_;
  const size_t n = e.body.size();
  rods.resize(n);
  for (const int rod : e.rods_in_body_order()) {
    const auto i = size_t(rod);
    const b2BodyId b = e.body[i];
    const b2Vec2 p = b2Body_GetPosition(b);
    const b2Vec2 v = b2Body_GetLinearVelocity(b);
    rods.position[i] = {p.x, p.y};
    rods.image[i] = e.image[i];
    if (def_.periodic) {  // a body may stray a little beyond an edge (periodic_images.h)
      const int wx = p.x < 0.0f ? 1 : (p.x >= float(def_.lx) ? -1 : 0);
      const int wy = p.y < 0.0f ? 1 : (p.y >= float(def_.ly) ? -1 : 0);
      rods.position[i] = {p.x + wx * def_.lx, p.y + wy * def_.ly};
      rods.image[i] = {e.image[i][0] - wx, e.image[i][1] - wy};
    }
    rods.angle[i] = e.angle[i];
    rods.velocity[i] = {v.x, v.y};
    rods.omega[i] = b2Body_GetAngularVelocity(b);
  }
}

// A rod's images move with it (periodic_images.h): what is set on a rod is
// set on every copy, and an impulse is shared as the mass is.
template <class F>
void Engine::Impl::each_copy(int rod, F f) const {
  f(body[size_t(rod)]);
  if (periodic) periodic->for_each_ghost(rod, [&](b2BodyId g, int, int) { f(g); });
}

void Engine::set_velocity(int rod, Vec2d v, double omega) {
  Impl& e = *impl_;
  e.pending.resize(e.body.size());
  e.pending[size_t(rod)] = {{float(v.x), float(v.y)}, float(omega), true};
  e.any_pending = true;
}

void Engine::Impl::flush_velocities() {
  // Setting a velocity only stores it (the bodies are awake), so the order of
  // the writes changes nothing but which memory is touched when.
  if (!any_pending) return;
  for (const int i : rods_in_body_order()) {
    PendingVelocity& p = pending[size_t(i)];
    if (!p.set) continue;
    each_copy(i, [&](b2BodyId b) {
      b2Body_SetLinearVelocity(b, p.v);
      b2Body_SetAngularVelocity(b, p.w);
    });
    p.set = false;
  }
  any_pending = false;
}

void Engine::apply_impulse(int rod, Vec2d j, double angular) {
  impl_->flush_velocities();
  const float share = impl_->periodic ? 1.0f / float(impl_->periodic->copies(rod)) : 1.0f;
  impl_->each_copy(rod, [&](b2BodyId b) {
    b2Body_ApplyLinearImpulseToCenter(b, {share * float(j.x), share * float(j.y)}, false);
    if (angular != 0.0) b2Body_ApplyAngularImpulse(b, share * float(angular), false);
  });
}

void Engine::set_angle(int rod, double a) {
  Impl& e = *impl_;
  e.each_copy(rod, [&](b2BodyId b) { b2Body_SetTransform(b, b2Body_GetPosition(b), rot_of(a)); });
  e.angle[size_t(rod)] = a;
}

size_t Engine::image_bodies() const { return impl_->periodic ? impl_->periodic->ghost_count() : 0; }

double Engine::mass(int rod) const { return impl_->mass[size_t(rod)]; }
double Engine::inertia(int rod) const { return impl_->inertia[size_t(rod)]; }

void Engine::begin_step() {
  Impl& e = *impl_;
  e.flush_velocities();
  if (def_.periodic && !e.periodic) {
    // The image margin (periodic_images.cpp) from the rods' reach and a skin:
    // Box2D's speculative distance and AABB margin and two steps' motion.
    const double skin = (4.0 * 0.005 + 0.05) * def_.length_units + 2.0 * def_.max_speed * def_.dt;
    e.periodic = std::make_unique<PeriodicImages>(e, e.reach, skin);
    e.periodic->resize(e.body.size());
    b2World_SetCustomFilterCallback(e.world, PeriodicImages::should_collide, nullptr);
  }
  if (e.periodic) e.periodic->before_step();
}

void Engine::step(Rods& rods, int split) {
  Impl& e = *impl_;
  b2SetLengthUnitsPerMeter(float(def_.length_units));
  e.flush_velocities();
  if (e.periodic) e.periodic->snapshot();
  e.step_dt = def_.dt / split;
  b2World_Step(e.world, float(e.step_dt), substeps_per_part(split));
  for (const int i : e.rods_in_body_order())
    e.angle[size_t(i)] = e.continuous_angle(i, b2Body_GetRotation(e.body[size_t(i)]));
  if (e.periodic) e.periodic->after_step();
  read(rods);
}

int Engine::substeps_per_part(int split) const {
  // At split 1 this is the whole step's substeps.
  return std::max((def_.substeps + split - 1) / split, std::min(def_.substeps, def_.part_substeps));
}

}  // namespace abrods
