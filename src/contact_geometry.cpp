#include "contact_geometry.h"

#include <algorithm>
#include <cmath>

#include "sim.h"

namespace abrods {

b2Transform ContactSide::pose() const {
  b2Transform xf = body->GetTransform();
  xf.p += shift;
  return xf;
}

namespace {

ContactSide side_of(const Sim& sim, b2Fixture* f) {
  ContactSide s;
  s.shape = f->GetShape();
  const FixtureTag tag = FixtureTag::of(f);
  if (tag.material != Material::Rod || !tag.ghost) {
    s.body = f->GetBody();
    return s;
  }
  // The ghost's own pose is only used to tell which image it is.
  s.body = sim.rods()[size_t(tag.rod)].body;
  const b2Vec2 d = f->GetBody()->GetPosition() - s.body->GetPosition();
  const auto& box = sim.box();
  s.shift.Set(float(box.lx * std::round(d.x / box.lx)), float(box.ly * std::round(d.y / box.ly)));
  return s;
}

void evaluate(b2Contact& c, const b2Transform& xa, const b2Transform& xb, float ra, float rb,
              FreshContact& out) {
  c.Evaluate(&out.manifold, xa, xb);
  if (out.manifold.pointCount > 0) out.world.Initialize(&out.manifold, xa, ra, xb, rb);
}

}  // namespace

float FreshContact::min_separation() const {
  float s = INFINITY;
  for (int k = 0; k < manifold.pointCount; ++k) s = std::min(s, world.separations[k]);
  return s;
}

void for_each_touching(const Sim& sim, const TouchingVisitor& f) {
  for_each_touching(sim, nullptr, f);
}

void for_each_touching(const Sim& sim, const SidesFilter& wanted, const TouchingVisitor& f) {
  // Evaluate is a const computation on the contact's shapes, but Box2D
  // declares it non-const and hands out const contacts from a const world.
  auto* c = const_cast<b2Contact*>(sim.world().GetContactList());
  ContactSide a, b;
  FreshContact fresh;
  for (; c; c = c->GetNext()) {
    if (!c->IsEnabled() || c->GetFixtureA()->IsSensor() || c->GetFixtureB()->IsSensor()) continue;
    a = side_of(sim, c->GetFixtureA());
    b = side_of(sim, c->GetFixtureB());
    if (a.body->GetType() != b2_dynamicBody && b.body->GetType() != b2_dynamicBody) continue;
    if (wanted && !wanted(a, b)) continue;
    const b2Transform xa = a.pose(), xb = b.pose();
    // Most candidate pairs of the broad phase are apart: a tight box test
    // first spares them the narrow phase.
    b2AABB ba, bb;
    a.shape->ComputeAABB(&ba, xa, c->GetChildIndexA());
    b.shape->ComputeAABB(&bb, xb, c->GetChildIndexB());
    if (!b2TestOverlap(ba, bb)) continue;
    evaluate(*c, xa, xb, a.shape->m_radius, b.shape->m_radius, fresh);
    if (fresh.manifold.pointCount > 0) f(*c, a, b, fresh);
  }
}

}  // namespace abrods
