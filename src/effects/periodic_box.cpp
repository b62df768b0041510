// Periodic boundaries for Box2D, which has none.
//
// A rod within a margin of an edge gets an image ("ghost") body on the far
// side: a dynamic body with the same shape, mass, position + shift and
// velocity. Box2D then finds and solves contacts across the seam as ordinary
// contacts, with the ghost standing in for the rod. After the step, what the
// solver did to each ghost (its change of velocity and its displacement beyond
// free flight) is added to the rod itself, and the ghosts are moved back onto
// the rod's images before the next step. A contact filter keeps exactly one
// copy of every pair: real-real always, real i with a ghost of j only for
// i < j, never ghost-ghost, so no interaction is counted twice. Ghosts do
// collide with static bodies: those contacts are the trap's periodic images.
//
// For a rod that touches others through one image at a time (every pair
// collision, and most contacts) this is the interior dynamics exactly, up to
// float rounding. A rod touching through two images at once has its two sets
// of contacts solved separately and their impulses summed (a Jacobi coupling
// between the images instead of Box2D's Gauss-Seidel): momentum is still
// conserved exactly and overlaps are still removed, but the iteration differs.
//
// A rod whose centre leaves the box swaps places with its ghost on the other
// side, so its contacts (and their warm-started impulses) survive the wrap;
// the image counter keeps the unwrapped position for displacement statistics.
#include <cmath>
#include <vector>

#include "effect.h"
#include "effects/registry.h"
#include "sim.h"

namespace abrods {
namespace {

struct Ghost {
  b2Body* body = nullptr;
  int sx = 0, sy = 0;  // image shift in box lengths
  b2Vec2 c0;           // centre before the step
  float a0 = 0.0f;
  b2Vec2 v_pre;  // the rod's velocity before the step
  float w_pre = 0.0f;
};

class PeriodicBox : public Effect, public b2ContactFilter {
 public:
  const char* name() const override { return "periodic-box"; }
  int stage() const override { return kBoundary; }
  bool acts_before_step() const override { return true; }
  bool acts_after_step() const override { return true; }

  void rods_created(Sim& sim) override {
    lx_ = sim.box().lx;
    ly_ = sim.box().ly;
    double reach = 0.0, vmax = 0.0;
    for (const auto& s : sim.species()) {
      reach = std::max(reach, s.shape.radius);
      vmax = std::max(vmax, s.v);
    }
    // A rod can touch across the seam only with its centre within `reach`
    // (plus Box2D's skin and one step's motion) of it.
    margin_on_ = reach + 0.5 + 2.0 * vmax * sim.dt();
    margin_off_ = margin_on_ + 1.0;
    ghosts_.assign(sim.rods().size(), {});
    sim.world().SetContactFilter(this);
  }

  bool ShouldCollide(b2Fixture* fa, b2Fixture* fb) override {
    if (!b2ContactFilter::ShouldCollide(fa, fb)) return false;  // the scene's own filter bits
    const FixtureTag a = FixtureTag::of(fa), b = FixtureTag::of(fb);
    if (a.material != Material::Rod || b.material != Material::Rod) return true;
    if (a.ghost && b.ghost) return false;
    if (!a.ghost && !b.ghost) return true;
    const int real = a.ghost ? b.rod : a.rod;
    const int image = a.ghost ? a.rod : b.rod;
    return real < image;
  }

  void before_step(Sim& sim) override {
    auto& rods = sim.rods();
    for (size_t i = 0; i < rods.size(); ++i) {
      b2Body* b = rods[i].body;
      const b2Vec2 c = b->GetWorldCenter();
      auto& gs = ghosts_[i];
      if (gs.empty() && !near_edge(c, margin_on_)) continue;
      update_ghost_set(sim, int(i), c);
      const b2Vec2 p = b->GetPosition();
      const float a = b->GetAngle();
      const b2Vec2 v = b->GetLinearVelocity();
      const float w = b->GetAngularVelocity();
      for (auto& g : gs) {
        const b2Vec2 s(float(g.sx * lx_), float(g.sy * ly_));
        g.body->SetTransform(p + s, a);
        g.body->SetLinearVelocity(v);
        g.body->SetAngularVelocity(w);
        g.c0 = g.body->GetWorldCenter();
        g.a0 = a;
        g.v_pre = v;
        g.w_pre = w;
      }
    }
  }

  void after_step(Sim& sim) override {
    auto& rods = sim.rods();
    const float h = float(sim.dt());
    for (size_t i = 0; i < rods.size(); ++i) {
      auto& gs = ghosts_[i];
      b2Body* b = rods[i].body;
      if (!gs.empty()) merge(b, gs, h);
      const auto [wx, wy] = sim.box().wrap_count(b->GetWorldCenter());
      if (wx != 0 || wy != 0) wrap(rods[i], gs, wx, wy);
    }
  }

  void finish(Sim&) override {}

 private:
  bool near_edge(b2Vec2 c, double m) const {
    return c.x < m || c.x > lx_ - m || c.y < m || c.y > ly_ - m;
  }

  // Adds the contact response of every ghost to the rod itself.
  static void merge(b2Body* b, std::vector<Ghost>& gs, float h) {
    b2Vec2 dv(0.0f, 0.0f), dc(0.0f, 0.0f);
    float dw = 0.0f, da = 0.0f;
    bool any = false;
    for (const auto& g : gs) {
      // The ghost started with the rod's pre-step velocity; with no contacts
      // Box2D would have moved it to exactly c0 + h v_pre (no forces act on it).
      const b2Vec2 vg = g.body->GetLinearVelocity();
      const float wg = g.body->GetAngularVelocity();
      const b2Vec2 free_c = g.c0 + h * g.v_pre;
      const float free_a = g.a0 + h * g.w_pre;
      const b2Vec2 ddc = g.body->GetWorldCenter() - free_c;
      const float dda = g.body->GetAngle() - free_a;
      const b2Vec2 ddv = vg - g.v_pre;
      const float ddw = wg - g.w_pre;
      if (ddc.x != 0.0f || ddc.y != 0.0f || dda != 0.0f || ddv.x != 0.0f || ddv.y != 0.0f ||
          ddw != 0.0f) {
        any = true;
        dv += ddv;
        dc += ddc;
        dw += ddw;
        da += dda;
      }
    }
    if (!any) return;
    const float a = b->GetAngle() + da;
    const b2Vec2 c = b->GetWorldCenter() + dc;
    const b2Rot q(a);
    b->SetTransform(c - b2Mul(q, b->GetLocalCenter()), a);
    b->SetLinearVelocity(b->GetLinearVelocity() + dv);
    b->SetAngularVelocity(b->GetAngularVelocity() + dw);
  }

  void update_ghost_set(Sim& sim, int i, b2Vec2 c) {
    auto& gs = ghosts_[size_t(i)];
    auto want = [&](double m, int sx, int sy) {
      const bool x_ok = sx == 0 || (sx > 0 ? c.x < m : c.x > lx_ - m);
      const bool y_ok = sy == 0 || (sy > 0 ? c.y < m : c.y > ly_ - m);
      return x_ok && y_ok;
    };
    // Drop images the rod has moved away from (hysteresis avoids churn).
    for (size_t k = 0; k < gs.size();) {
      if (!want(margin_off_, gs[k].sx, gs[k].sy)) {
        sim.world().DestroyBody(gs[k].body);
        gs[k] = gs.back();
        gs.pop_back();
      } else {
        ++k;
      }
    }
    for (int sx = -1; sx <= 1; ++sx)
      for (int sy = -1; sy <= 1; ++sy) {
        if ((sx == 0 && sy == 0) || !want(margin_on_, sx, sy)) continue;
        bool have = false;
        for (const auto& g : gs) have |= g.sx == sx && g.sy == sy;
        if (have) continue;
        const Rod& r = sim.rods()[size_t(i)];
        Ghost g;
        g.sx = sx;
        g.sy = sy;
        g.body = sim.create_rod_body(r.species, r.body->GetPosition(), r.body->GetAngle(),
                                     FixtureTag{Material::Rod, true, i});
        gs.push_back(g);
      }
  }

  // The rod's centre left the box: it moves by (wx, wy) box lengths.
  void wrap(Rod& rod, std::vector<Ghost>& gs, int wx, int wy) const {
    b2Body* old = rod.body;
    const b2Vec2 shift(float(wx * lx_), float(wy * ly_));
    rod.image[0] -= wx;
    rod.image[1] -= wy;
    size_t k = 0;
    while (k < gs.size() && !(gs[k].sx == wx && gs[k].sy == wy)) ++k;
    if (k == gs.size()) {  // no image there (cannot happen with a sane margin)
      old->SetTransform(old->GetPosition() + shift, old->GetAngle());
      return;
    }
    // The ghost on the far side becomes the rod; the rod becomes its image.
    b2Body* nb = gs[k].body;
    nb->SetTransform(old->GetPosition() + shift, old->GetAngle());
    nb->SetLinearVelocity(old->GetLinearVelocity());
    nb->SetAngularVelocity(old->GetAngularVelocity());
    nb->SetLinearDamping(old->GetLinearDamping());
    nb->SetAngularDamping(old->GetAngularDamping());
    old->SetLinearDamping(0.0f);
    old->SetAngularDamping(0.0f);
    retag(nb, false);
    retag(old, true);
    rod.body = nb;
    gs[k].body = old;
    for (auto& g : gs) {
      g.sx -= wx;
      g.sy -= wy;
    }
  }

  static void retag(b2Body* b, bool ghost) {
    for (b2Fixture* f = b->GetFixtureList(); f; f = f->GetNext()) {
      FixtureTag t = FixtureTag::of(f);
      t.ghost = ghost;
      f->GetUserData().pointer = t.pack();
      f->Refilter();  // contacts are filtered again under the new roles
    }
  }

  double lx_ = 0.0, ly_ = 0.0;
  double margin_on_ = 0.0, margin_off_ = 0.0;
  std::vector<std::vector<Ghost>> ghosts_;
};

}  // namespace

std::unique_ptr<Effect> make_periodic_box(const Scene& sc) {
  if (sc.box.type != "periodic") return nullptr;
  return std::make_unique<PeriodicBox>();
}

}  // namespace abrods
