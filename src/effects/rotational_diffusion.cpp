// Rotational diffusion with persistence time tau: D_r = 1/tau, so that a free
// rod's orientation correlation is <cos(a(t) - a(0))> = exp(-t/tau).
//
// Overdamped: each step the angle gets an increment da ~ N(0, 2 D_r dt),
// given to Box2D as an angular velocity da/dt so that contacts can resist the
// turn (a jammed rod cannot rotate through its neighbours). Box2D caps a step's
// rotation at pi/2; an increment beyond kSolverTurn is instead applied directly
// to the orientation before the step, so that the orientation statistics stay
// exact for any tau (even tau << dt) and nothing is silently clipped. Such a
// jump is not taken when the turned rod would overlap the trap or a wall,
// which would otherwise push it out on the far side: a wall blocks the turn,
// as it blocks a turn through the solver.
//
// Inertial: an angular impulse I gamma sqrt(2 D_r dt) xi per step against the
// angular damping gamma = 1/tau_m, which gives D_r at times >> tau_m.
#include <cmath>

#include "effect.h"
#include "effects/registry.h"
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
    for (int k = 0; k < poly->m_count; ++k) r = std::max(r, (poly->m_vertices[k] - b->GetLocalCenter()).Length());
  }
  StaticOverlap q(b, a);
  b2AABB box;
  const b2Vec2 c = b->GetWorldCenter();
  box.lowerBound = c - b2Vec2(r, r);
  box.upperBound = c + b2Vec2(r, r);
  sim.world().QueryAABB(&q, box);
  return q.hit;
}

class RotationalDiffusion : public Effect {
 public:
  RotationalDiffusion(bool inertial, double tau_m) : inertial_(inertial), gamma_(1.0 / tau_m) {}
  const char* name() const override { return "rotational-diffusion"; }
  int stage() const override { return kNoise; }
  bool acts_before_step() const override { return true; }

  void rods_created(Sim& sim) override {
    rng_ = sim.make_rng(name());
    sigma_.clear();
    for (const auto& r : sim.rods())
      sigma_.push_back(std::sqrt(2.0 * sim.species()[size_t(r.species)].rot_diff * sim.dt()));
  }

  void before_step(Sim& sim) override {
    auto& rods = sim.rods();
    const double dt = sim.dt();
    for (size_t i = 0; i < rods.size(); ++i) {
      if (sigma_[i] == 0.0) continue;
      b2Body* b = rods[i].body;
      const double da = sigma_[i] * rng_.normal();
      if (inertial_) {
        b->ApplyAngularImpulse(float(b->GetInertia() * gamma_ * da), false);
      } else if (std::fabs(da) <= kSolverTurn) {
        b->SetAngularVelocity(b->GetAngularVelocity() + float(da / dt));
      } else {
        const float a = float(std::remainder(b->GetAngle() + da, 2.0 * 3.14159265358979323846));
        if (!blocked_by_static(sim, b, a)) b->SetTransform(b->GetPosition(), a);
      }
    }
  }

 private:
  bool inertial_;
  double gamma_;
  Rng rng_;
  std::vector<double> sigma_;
};

}  // namespace

std::unique_ptr<Effect> make_rotational_diffusion(const Scene& sc) {
  bool any = false;
  for (const auto& s : sc.species) any |= std::isfinite(s.tau);
  if (!any) return nullptr;
  return std::make_unique<RotationalDiffusion>(sc.dynamics == "inertial", sc.momentum_time);
}

}  // namespace abrods
