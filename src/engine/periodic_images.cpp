#include "engine/periodic_images.h"

#include <cmath>

namespace abrods {

PeriodicImages::PeriodicImages(Engine::Impl& e, double margin)
    : e_(e), lx_(e.def.lx), ly_(e.def.ly), margin_on_(margin), margin_off_(margin + 0.5) {}

bool PeriodicImages::should_collide(b2ShapeId sa, b2ShapeId sb, void*) {
  const ShapeTag a = ShapeTag::of(sa), b = ShapeTag::of(sb);
  if (a.material != Material::Rod || b.material != Material::Rod) return true;
  if (a.ghost && b.ghost) return false;
  if (!a.ghost && !b.ghost) return true;
  const int real = a.ghost ? b.rod : a.rod;
  const int image = a.ghost ? a.rod : b.rod;
  return real < image;
}

bool PeriodicImages::near_edge(b2Vec2 c, double m) const {
  return c.x < m || c.x > lx_ - m || c.y < m || c.y > ly_ - m;
}

void PeriodicImages::clear() {
  for (auto& gs : ghosts_) {
    for (auto& g : gs) b2DestroyBody(g.body);  // destroys the joint too
    gs.clear();
  }
}

void PeriodicImages::before_step() {
  for (size_t i = 0; i < ghosts_.size(); ++i) {
    const b2BodyId b = e_.body[i];
    const b2Transform xf = b2Body_GetTransform(b);
    auto& gs = ghosts_[i];
    if (gs.empty() && !near_edge(xf.p, margin_on_)) continue;
    if (update_ghost_set(int(i), xf.p)) tie(int(i));
    const b2Vec2 v = b2Body_GetLinearVelocity(b);
    const float w = b2Body_GetAngularVelocity(b);
    for (auto& g : gs) {
      b2Body_SetTransform(g.body, {float(xf.p.x + g.sx * lx_), float(xf.p.y + g.sy * ly_)}, xf.q);
      b2Body_SetLinearVelocity(g.body, v);
      b2Body_SetAngularVelocity(g.body, w);
    }
  }
}

void PeriodicImages::after_step() {
  for (size_t i = 0; i < ghosts_.size(); ++i) {
    const b2Vec2 c = b2Body_GetPosition(e_.body[i]);
    // A body wraps only once its centre is kSlack beyond an edge, so that a
    // rod pressed against others across a seam does not swap roles (and lose
    // its warm-started contacts) at every jitter; Engine::read reports the
    // wrapped position all the same.
    const float s = float(kSlack);
    const int wx = c.x < -s ? 1 : (c.x >= float(lx_) + s ? -1 : 0);
    const int wy = c.y < -s ? 1 : (c.y >= float(ly_) + s ? -1 : 0);
    if (wx != 0 || wy != 0) wrap(int(i), wx, wy);
  }
}

bool PeriodicImages::update_ghost_set(int i, b2Vec2 c) {
  auto& gs = ghosts_[size_t(i)];
  bool changed = false;
  auto want = [&](double m, int sx, int sy) {
    const bool x_ok = sx == 0 || (sx > 0 ? c.x < m : c.x > lx_ - m);
    const bool y_ok = sy == 0 || (sy > 0 ? c.y < m : c.y > ly_ - m);
    return x_ok && y_ok;
  };
  // Drop images the rod has moved away from (hysteresis avoids churn).
  for (size_t k = 0; k < gs.size();) {
    if (!want(margin_off_, gs[k].sx, gs[k].sy)) {
      b2DestroyBody(gs[k].body);
      gs[k] = gs.back();
      gs.pop_back();
      changed = true;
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
      Ghost g;
      g.sx = sx;
      g.sy = sy;
      const Vec2d p{c.x + sx * lx_, c.y + sy * ly_};
      g.body = e_.create_body(*e_.shape[size_t(i)], p, e_.angle[size_t(i)],
                              ShapeTag{Material::Rod, true, i}, true);
      gs.push_back(g);
      changed = true;
    }
  return changed;
}

void PeriodicImages::tie(int i) {
  auto& gs = ghosts_[size_t(i)];
  const b2BodyId real = e_.body[size_t(i)];
  const float share = 1.0f / float(1 + gs.size());
  b2MassData md{};
  md.mass = float(e_.mass[size_t(i)]) * share;
  md.center = {0.0f, 0.0f};
  md.rotationalInertia = float(e_.inertia[size_t(i)]) * share;
  b2Body_SetMassData(real, md);
  for (auto& g : gs) {
    b2Body_SetMassData(g.body, md);
    if (B2_IS_NON_NULL(g.joint) && b2Joint_IsValid(g.joint)) b2DestroyJoint(g.joint);
    b2MotorJointDef jd = b2DefaultMotorJointDef();
    jd.bodyIdA = real;
    jd.bodyIdB = g.body;
    jd.linearOffset = {float(g.sx * lx_), float(g.sy * ly_)};
    jd.angularOffset = 0.0f;
    jd.maxForce = 1e30f;
    jd.maxTorque = 1e30f;
    jd.correctionFactor = 0.3f;
    jd.collideConnected = false;
    g.joint = b2CreateMotorJoint(e_.world, &jd);
  }
}

// The rod's centre left the box: it moves by (wx, wy) box lengths. The ghost
// on the far side becomes the rod, the rod its image.
void PeriodicImages::wrap(int i, int wx, int wy) {
  auto& gs = ghosts_[size_t(i)];
  e_.image[size_t(i)][0] -= wx;
  e_.image[size_t(i)][1] -= wy;
  const b2BodyId old = e_.body[size_t(i)];
  size_t k = 0;
  while (k < gs.size() && !(gs[k].sx == wx && gs[k].sy == wy)) ++k;
  if (k == gs.size()) {  // no image there (a rod faster than the margin allows)
    const b2Transform xf = b2Body_GetTransform(old);
    b2Body_SetTransform(old, {float(xf.p.x + wx * lx_), float(xf.p.y + wy * ly_)}, xf.q);
    retag(old, false);
    for (auto& g : gs) b2DestroyBody(g.body);
    gs.clear();
    b2MassData md{float(e_.mass[size_t(i)]), {0.0f, 0.0f}, float(e_.inertia[size_t(i)])};
    b2Body_SetMassData(old, md);
    return;
  }
  e_.body[size_t(i)] = gs[k].body;
  gs[k].body = old;
  retag(e_.body[size_t(i)], false);
  retag(old, true);
  for (auto& g : gs) {
    g.sx -= wx;
    g.sy -= wy;
  }
  tie(i);
}

void PeriodicImages::retag(b2BodyId b, bool ghost) {
  b2ShapeId shapes[8];
  const int n = b2Body_GetShapes(b, shapes, 8);
  for (int k = 0; k < n; ++k) {
    ShapeTag t = ShapeTag::of(shapes[k]);
    t.ghost = ghost;
    b2Shape_SetUserData(shapes[k], t.pack());
    // Flip the parity bit: Box2D drops the shape's contacts and pairs it
    // again through the filter, under its new role.
    b2Filter f = b2Shape_GetFilter(shapes[k]);
    f.maskBits ^= kParityBits;
    b2Shape_SetFilter(shapes[k], f);
  }
}

}  // namespace abrods
