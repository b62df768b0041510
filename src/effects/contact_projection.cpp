// Contact projection: after Box2D's step, moves apart every pair of shapes
// that overlaps deeper than a tolerance tol, until none does.
//
// Box2D corrects overlaps softly: a position iteration removes a fifth of the
// overlap beyond its slop (Baumgarte factor 0.2), and it stops at three slops.
// Rods driven into a jam gain up to v dt of overlap every step, and in a pile
// many rods deep the soft correction lags behind: overlaps of most of a rod
// width were seen after minutes. This pass is a non-linear Gauss-Seidel
// projection onto the non-overlap constraints (position-based dynamics): at
// each touching point with separation s < -tol/2 at the current poses, the two
// bodies move apart along the normal n by the whole C = -(s + tol/2), shared
// as a contact impulse would share it,
//
//   P = C / (1/m_a + 1/m_b + (r_a x n)^2 / I_a + (r_b x n)^2 / I_b) n,
//   c_a -= P / m_a,  phi_a -= (r_a x P) / I_a,  c_b += P / m_b,  phi_b += (r_b x P) / I_b,
//
// sweeping the touching contacts until the deepest is within tol. The moves
// make new contacts, so the contacts are then recomputed from scratch at the
// new poses, and the sweeps resume, until a fresh look finds nothing deeper
// than tol or the sweep budget is spent (counted, and reported at the end).
// A periodic image is its rod (contact_geometry.h), so a pair across a seam
// is projected exactly as in the interior. Velocities are left alone.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "contact_geometry.h"
#include "effect.h"
#include "effects/registry.h"
#include "sim.h"
#include "units.h"

namespace abrods {
namespace {

struct Particle {
  b2Body* body = nullptr;
  b2Vec2 c;  // centre of mass
  float a = 0.0f;
  b2Rot q;  // of a, kept alongside: poses are taken far more often than angles change
  float inv_m = 0.0f, inv_i = 0.0f;
  int version = 0;     // bumped by every move, so that a settled pair is not looked at again
  bool moved = false;  // since the last commit
  bool dirty = false;  // committed since the last gather
  b2Transform pose(b2Vec2 shift) const {
    b2Transform xf;
    xf.q = q;
    xf.p = c - b2Mul(q, body->GetLocalCenter()) + shift;
    return xf;
  }
  void turn(float da) {
    if (da == 0.0f) return;  // static bodies, and pushes through the centre
    a += da;
    q.Set(a);
  }
};

struct Item {
  b2Manifold manifold;
  int pa = 0, pb = 0;
  int va = -1, vb = -1;  // the particles' versions when this pair was last found settled
  b2Vec2 sa, sb;
  float ra = 0.0f, rb = 0.0f;
};

class ContactProjection : public Effect {
 public:
  ContactProjection(double tol_cm, int sweeps)
      : tol_(float(units::to_internal(tol_cm))), max_sweeps_(sweeps) {}
  const char* name() const override { return "contact-projection"; }
  int stage() const override { return kContact; }
  bool acts_after_step() const override { return true; }

  void after_step(Sim& sim) override {
    int sweeps = 0;
    items_.clear();
    float deepest = gather(sim, false);
    while (deepest > tol_ && sweeps < max_sweeps_) {
      // The sweeps settle the pairs on their manifolds of the last look; the
      // stricter inner goal leaves room for what a fresh look finds moved.
      while (sweeps < max_sweeps_ && sweep(sweeps % 2 == 1) > 0.5f * tol_) ++sweeps;
      ++sweeps;
      commit(sim);
      deepest = gather(sim, true);
    }
    release();
    if (deepest > tol_) {
      ++failed_steps_;
      worst_ = std::max(worst_, deepest);
    }
  }

  void finish(Sim& sim) override {
    if (failed_steps_ == 0) return;
    std::fprintf(stderr,
                 "abrods: contact projection: %ld of %ld steps kept an overlap deeper than "
                 "%g cm (deepest %g cm); raise --contact.projection-sweeps\n",
                 failed_steps_, sim.steps(), units::to_cm(tol_), units::to_cm(worst_));
  }

 private:
  // The particle slot of a body, kept in its user data while a step lasts.
  int slot(b2Body* b) {
    uintptr_t& u = b->GetUserData().pointer;
    if (u == 0) {
      Particle p;
      p.body = b;
      p.c = b->GetWorldCenter();
      p.a = b->GetAngle();
      p.q = b->GetTransform().q;
      if (b->GetType() == b2_dynamicBody) {
        p.inv_m = 1.0f / b->GetMass();
        const b2Vec2 lc = b->GetLocalCenter();
        p.inv_i = 1.0f / (b->GetInertia() - b->GetMass() * b2Dot(lc, lc));
      }
      particles_.push_back(p);
      u = particles_.size();
    }
    return int(u - 1);
  }

  bool dirty(const b2Body* b) const {
    const uintptr_t u = const_cast<b2Body*>(b)->GetUserData().pointer;
    return u != 0 && particles_[u - 1].dirty;
  }

  // Collects the touching contacts at the bodies' current poses and returns
  // the deepest overlap. A later look re-examines only the pairs with a body
  // that moved; the others keep their manifolds.
  float gather(Sim& sim, bool moved_only) {
    float deepest = 0.0f;
    if (moved_only) {
      size_t kept = 0;
      for (const Item& it : items_)
        if (!particles_[size_t(it.pa)].dirty && !particles_[size_t(it.pb)].dirty)
          items_[kept++] = it;
      items_.resize(kept);
    }
    auto wanted = [&](const ContactSide& a, const ContactSide& b) {
      return !moved_only || dirty(a.body) || dirty(b.body);
    };
    for_each_touching(
        sim, wanted,
        [&](b2Contact&, const ContactSide& a, const ContactSide& b, const FreshContact& f) {
          Item it;
          it.manifold = f.manifold;
          it.pa = slot(a.body);
          it.pb = slot(b.body);
          it.sa = a.shift;
          it.sb = b.shift;
          it.ra = a.shape->m_radius;
          it.rb = b.shape->m_radius;
          items_.push_back(it);
          deepest = std::max(deepest, -f.min_separation());
        });
    for (Particle& p : particles_) p.dirty = false;
    return deepest;
  }

  // One Gauss-Seidel sweep, forward or backward (alternating carries a push
  // both ways along a pile); returns the deepest overlap it met.
  float sweep(bool backward) {
    float deepest = 0.0f;
    const size_t n = items_.size();
    for (size_t j = 0; j < n; ++j)
      deepest = std::max(deepest, settle(items_[backward ? n - 1 - j : j]));
    return deepest;
  }

  float settle(Item& it) {
    Particle& pa = particles_[size_t(it.pa)];
    Particle& pb = particles_[size_t(it.pb)];
    if (pa.version == it.va && pb.version == it.vb) return 0.0f;
    const float target = 0.25f * tol_;
    float deepest = 0.0f;
    bool moved = false;
    b2WorldManifold wm;
    for (int k = 0; k < it.manifold.pointCount; ++k) {
      wm.Initialize(&it.manifold, pa.pose(it.sa), it.ra, pb.pose(it.sb), it.rb);
      const float s = wm.separations[k];
      deepest = std::max(deepest, -s);
      if (s >= -target) continue;
      const b2Vec2 n = wm.normal;
      const b2Vec2 ra = wm.points[k] - (pa.c + it.sa);
      const b2Vec2 rb = wm.points[k] - (pb.c + it.sb);
      const float rna = b2Cross(ra, n), rnb = b2Cross(rb, n);
      const float K = pa.inv_m + pb.inv_m + pa.inv_i * rna * rna + pb.inv_i * rnb * rnb;
      if (K <= 0.0f) continue;
      const b2Vec2 P = (-(s + target) / K) * n;
      pa.c -= pa.inv_m * P;
      pa.turn(-pa.inv_i * b2Cross(ra, P));
      pb.c += pb.inv_m * P;
      pb.turn(pb.inv_i * b2Cross(rb, P));
      moved = true;
    }
    if (moved) {
      for (Particle* p : {&pa, &pb}) {
        if (p->inv_m == 0.0f) continue;
        ++p->version;
        p->moved = true;
      }
    } else {
      it.va = pa.version;
      it.vb = pb.version;
    }
    return deepest;
  }

  void commit(Sim& sim) {
    for (Particle& p : particles_) {
      if (!p.moved) continue;
      rewrap(sim, p);
      const b2Transform xf = p.pose(b2Vec2(0.0f, 0.0f));
      p.body->SetTransform(xf.p, p.a);
      p.moved = false;
      p.dirty = true;
    }
  }

  // A rod pushed across a periodic edge re-enters on the other side. Its
  // images are only rebuilt before the next step (periodic_box.cpp), so until
  // then the rods it left behind across the edge do not see it: a rare and
  // one-step blind spot, rather than a second copy of the ghost bookkeeping.
  static void rewrap(Sim& sim, Particle& p) {
    const BoxGeometry& box = sim.box();
    if (!box.periodic()) return;
    const auto [wx, wy] = box.wrap_count(p.c);
    if (wx == 0 && wy == 0) return;
    const b2Vec2 shift(float(wx * box.lx), float(wy * box.ly));
    p.c += shift;
    Rod& rod = sim.rods()[size_t(FixtureTag::of(p.body->GetFixtureList()).rod)];
    rod.image[0] -= wx;
    rod.image[1] -= wy;
  }

  void release() {
    for (Particle& p : particles_) p.body->GetUserData().pointer = 0;
    particles_.clear();
    items_.clear();
  }

  float tol_;
  int max_sweeps_;
  std::vector<Particle> particles_;
  std::vector<Item> items_;
  long failed_steps_ = 0;
  float worst_ = 0.0f;
};

}  // namespace

std::unique_ptr<Effect> make_contact_projection(const Scene& sc) {
  if (!sc.contact.projection) return nullptr;
  return std::make_unique<ContactProjection>(sc.contact.projection_tolerance,
                                             sc.contact.projection_sweeps);
}

}  // namespace abrods
