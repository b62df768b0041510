#include "effects/turn.h"

#include <algorithm>
#include <cmath>

#include "sim.h"

namespace abrods {
namespace {

constexpr double kSolverTurn = 0.25 * 3.14159265358979323846;

// Would body b, turned to angle a about its origin (its centre of mass),
// overlap a static fixture?
class StaticOverlap : public b2QueryCallback {
 public:
  StaticOverlap(b2Body* b, float a) : body_(b) { xf_.Set(b->GetPosition(), a); }
  bool ReportFixture(b2Fixture* f) override {
    if (f->GetBody()->GetType() != b2_staticBody) return true;
    for (b2Fixture* g = body_->GetFixtureList(); g; g = g->GetNext())
      for (int32 child = 0; child < f->GetShape()->GetChildCount(); ++child)
        if (b2TestOverlap(g->GetShape(), 0, f->GetShape(), child, xf_,
                          f->GetBody()->GetTransform())) {
          hit = true;
          return false;
        }
    return true;
  }
  bool hit = false;

 private:
  b2Body* body_;
  b2Transform xf_;
};

bool blocked_by_static(Sim& sim, b2Body* b, float a) {
  float r = 0.0f;
  for (b2Fixture* f = b->GetFixtureList(); f; f = f->GetNext()) {
    const auto* poly = static_cast<const b2PolygonShape*>(f->GetShape());
    for (int k = 0; k < poly->m_count; ++k)
      r = std::max(r, (poly->m_vertices[k] - b->GetLocalCenter()).Length());
  }
  StaticOverlap q(b, a);
  b2AABB box;
  const b2Vec2 c = b->GetWorldCenter();
  box.lowerBound = c - b2Vec2(r, r);
  box.upperBound = c + b2Vec2(r, r);
  sim.world().QueryAABB(&q, box);
  return q.hit;
}

}  // namespace

void turn_rod(Sim& sim, b2Body* b, double da, double gamma) {
  if (gamma > 0.0) {
    b->ApplyAngularImpulse(float(b->GetInertia() * gamma * da), false);
  } else if (std::fabs(da) <= kSolverTurn) {
    b->SetAngularVelocity(b->GetAngularVelocity() + float(da / sim.dt()));
  } else {
    const float a = float(std::remainder(b->GetAngle() + da, 2.0 * 3.14159265358979323846));
    if (!blocked_by_static(sim, b, a)) b->SetTransform(b->GetPosition(), a);
  }
}

}  // namespace abrods
