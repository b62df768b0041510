#include "engine/periodic_images.h"

#include <cmath>

namespace abrods {

PeriodicImages::PeriodicImages(Engine::Impl& e, double margin)
    : e_(e),
      lx_(e.def.lx),
      ly_(e.def.ly),
      margin_on_(margin),
      margin_off_(margin + 1.0),
      h_(float(e.def.dt)) {}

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
    for (auto& g : gs) b2DestroyBody(g.body);
    gs.clear();
  }
}

void PeriodicImages::before_step() {
  for (size_t i = 0; i < ghosts_.size(); ++i) {
    const b2BodyId b = e_.body[i];
    const b2Transform xf = b2Body_GetTransform(b);
    auto& gs = ghosts_[i];
    if (gs.empty() && !near_edge(xf.p, margin_on_)) continue;
    update_ghost_set(int(i), xf.p);
    const b2Vec2 v = b2Body_GetLinearVelocity(b);
    const float w = b2Body_GetAngularVelocity(b);
    for (auto& g : gs) {
      const b2Vec2 p{float(xf.p.x + g.sx * lx_), float(xf.p.y + g.sy * ly_)};
      b2Body_SetTransform(g.body, p, xf.q);
      b2Body_SetLinearVelocity(g.body, v);
      b2Body_SetAngularVelocity(g.body, w);
      g.c0 = p;
      g.q0 = xf.q;
      g.v_pre = v;
      g.w_pre = w;
    }
  }
}

void PeriodicImages::after_step() {
  for (size_t i = 0; i < ghosts_.size(); ++i) {
    if (!ghosts_[i].empty()) merge(int(i));
    const b2Vec2 c = b2Body_GetPosition(e_.body[i]);
    const int wx = c.x < 0.0f ? 1 : (c.x >= float(lx_) ? -1 : 0);
    const int wy = c.y < 0.0f ? 1 : (c.y >= float(ly_) ? -1 : 0);
    if (wx != 0 || wy != 0) wrap(int(i), wx, wy);
  }
}

// Adds the contact response of every ghost of rod i to the rod itself.
void PeriodicImages::merge(int i) {
  b2Vec2 dv{0.0f, 0.0f}, dc{0.0f, 0.0f};
  float dw = 0.0f, da = 0.0f;
  bool any = false;
  for (const auto& g : ghosts_[size_t(i)]) {
    // A ghost feels no force and no damping: without contacts Box2D moves it
    // to exactly c0 + h v_pre, turned by h w_pre.
    const b2Transform xf = b2Body_GetTransform(g.body);
    const b2Vec2 vg = b2Body_GetLinearVelocity(g.body);
    const float wg = b2Body_GetAngularVelocity(g.body);
    const b2Vec2 ddc = b2Sub(xf.p, b2MulAdd(g.c0, h_, g.v_pre));
    const float dda = float(turn_between(g.q0, xf.q)) - h_ * g.w_pre;
    const b2Vec2 ddv = b2Sub(vg, g.v_pre);
    const float ddw = wg - g.w_pre;
    if (ddc.x != 0.0f || ddc.y != 0.0f || dda != 0.0f || ddv.x != 0.0f || ddv.y != 0.0f ||
        ddw != 0.0f) {
      any = true;
      dv = b2Add(dv, ddv);
      dc = b2Add(dc, ddc);
      dw += ddw;
      da += dda;
    }
  }
  if (!any) return;
  const b2BodyId b = e_.body[size_t(i)];
  const b2Transform xf = b2Body_GetTransform(b);
  const double a = e_.continuous_angle(i, xf.q) + double(da);
  b2Body_SetTransform(b, b2Add(xf.p, dc), rot_of(a));
  e_.angle[size_t(i)] = a;
  b2Body_SetLinearVelocity(b, b2Add(b2Body_GetLinearVelocity(b), dv));
  b2Body_SetAngularVelocity(b, b2Body_GetAngularVelocity(b) + dw);
}

void PeriodicImages::update_ghost_set(int i, b2Vec2 c) {
  auto& gs = ghosts_[size_t(i)];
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
                              ShapeTag{Material::Rod, true, i}, false);
      gs.push_back(g);
    }
}

// The rod's centre left the box: it moves by (wx, wy) box lengths. The ghost
// on the far side becomes the rod, the rod its image.
void PeriodicImages::wrap(int i, int wx, int wy) {
  auto& gs = ghosts_[size_t(i)];
  e_.image[size_t(i)][0] -= wx;
  e_.image[size_t(i)][1] -= wy;
  const b2BodyId old = e_.body[size_t(i)];
  const b2Transform xf = b2Body_GetTransform(old);
  const b2Vec2 p{float(xf.p.x + wx * lx_), float(xf.p.y + wy * ly_)};
  size_t k = 0;
  while (k < gs.size() && !(gs[k].sx == wx && gs[k].sy == wy)) ++k;
  if (k == gs.size()) {  // no image there (a rod faster than the margin allows)
    b2Body_SetTransform(old, p, xf.q);
    retag(old, false);
    return;
  }
  const b2BodyId nb = gs[k].body;
  b2Body_SetTransform(nb, p, xf.q);
  b2Body_SetLinearVelocity(nb, b2Body_GetLinearVelocity(old));
  b2Body_SetAngularVelocity(nb, b2Body_GetAngularVelocity(old));
  b2Body_SetLinearDamping(nb, b2Body_GetLinearDamping(old));
  b2Body_SetAngularDamping(nb, b2Body_GetAngularDamping(old));
  b2Body_SetLinearDamping(old, 0.0f);
  b2Body_SetAngularDamping(old, 0.0f);
  retag(nb, false);
  retag(old, true);
  e_.body[size_t(i)] = nb;
  gs[k].body = old;
  for (auto& g : gs) {
    g.sx -= wx;
    g.sy -= wy;
  }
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
