#include "engine/periodic_images.h"

#include <algorithm>
#include <cmath>

namespace abrods {

// The filter keeps a pair that meets across a seam only as (rod i, image of
// rod j) with i < j, so rod j must have its image whenever any rod could touch
// it across the seam: whenever its centre is within two reaches (its own and
// the other rod's, which may lie in its own margin, tip first), the skin and
// kSlack of the edge (the other rod's body may have strayed that far beyond
// the edge towards it: a body wraps only kSlack past it). A margin of one
// reach, as once, let rods near a seam pass through each other
// (test_periodic.cpp, CollisionPastTheRightEdgeMatchesInterior). The margin is
// of the centre, not of the rod's bounding box: a box turns with the rod, and a
// fast-turning rod would make and drop its images at every step.
PeriodicImages::PeriodicImages(Engine::Impl& e, double reach, double skin)
    : e_(e),
      lx_(e.def.lx),
      ly_(e.def.ly),
      margin_on_(2.0 * reach + skin + kSlack),
      margin_off_(2.0 * reach + skin + kSlack + 0.5) {}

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
  std::fill(tied_.begin(), tied_.end(), 0);  // the rods' bodies are made anew, untied
}

size_t PeriodicImages::ghost_count() const {
  size_t n = 0;
  for (const auto& gs : ghosts_) n += gs.size();
  return n;
}

bool PeriodicImages::touches_through_two(int i) const {
  // Images first: most touch nothing, and then the rod's own (longer)
  // contact list need not be walked.
  b2ContactData one[1];
  bool image = false;
  for (const auto& g : ghosts_[size_t(i)])
    if (!image && b2Body_GetContactData(g.body, one, 1) > 0) image = true;
  return image && b2Body_GetContactData(e_.body[size_t(i)], one, 1) > 0;
}

void PeriodicImages::before_step() {
  // The poses read first, in the order of Box2D's arrays; the changes, which
  // create and destroy bodies, in rod order as always (one rod's changes move
  // no other rod).
  pose_.resize(ghosts_.size());
  for (const int i : e_.rods_in_body_order()) pose_[size_t(i)] = e_.pose(i);
  for (size_t i = 0; i < ghosts_.size(); ++i) {
    const b2BodyId b = e_.body[i];
    const b2Transform xf = pose_[i];
    auto& gs = ghosts_[i];
    if (gs.empty() && !near_edge(xf.p, margin_on_)) continue;
    const bool changed = update_ghost_set(int(i), xf.p);
    const bool want_tied = !gs.empty() && touches_through_two(int(i));
    if (want_tied && (changed || !tied_[i]))
      tie(int(i));
    else if (!want_tied && tied_[i])
      untie(int(i));
    const b2Vec2 v = b2Body_GetLinearVelocity(b);
    const float w = b2Body_GetAngularVelocity(b);
    for (auto& g : gs) {
      b2Body_SetTransform(g.body, {float(xf.p.x + g.sx * lx_), float(xf.p.y + g.sy * ly_)}, xf.q);
      b2Body_SetLinearVelocity(g.body, v);
      b2Body_SetAngularVelocity(g.body, w);
    }
  }
}

void PeriodicImages::snapshot() {
  for (auto& gs : ghosts_)
    for (auto& g : gs) {
      const b2Transform xf = b2Body_GetTransform(g.body);
      g.c0 = xf.p;
      g.q0 = xf.q;
      g.v0 = b2Body_GetLinearVelocity(g.body);
      g.w0 = b2Body_GetAngularVelocity(g.body);
    }
}

// Adds the contact response of every ghost of an untied rod to the rod.
void PeriodicImages::merge(int i) {
  const float h = float(e_.step_dt);
  b2Vec2 dv{0.0f, 0.0f}, dc{0.0f, 0.0f};
  float dw = 0.0f, da = 0.0f;
  bool any = false;
  for (const auto& g : ghosts_[size_t(i)]) {
    // An untied ghost feels no force and no damping: without contacts Box2D
    // moves it to exactly c0 + h v0, turned by h w0. One with no contact pair
    // at all after the step (O(1): its capacity) had none during it.
    if (b2Body_GetContactCapacity(g.body) == 0) continue;
    const b2Transform xf = b2Body_GetTransform(g.body);
    const b2Vec2 ddc = b2Sub(xf.p, b2MulAdd(g.c0, h, g.v0));
    const float dda = float(turn_between(g.q0, xf.q)) - h * g.w0;
    const b2Vec2 ddv = b2Sub(b2Body_GetLinearVelocity(g.body), g.v0);
    const float ddw = b2Body_GetAngularVelocity(g.body) - g.w0;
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
  const double a = e_.angle[size_t(i)] + double(da);
  b2Body_SetTransform(b, b2Add(b2Body_GetPosition(b), dc), rot_of(a));
  e_.angle[size_t(i)] = a;
  b2Body_SetLinearVelocity(b, b2Add(b2Body_GetLinearVelocity(b), dv));
  b2Body_SetAngularVelocity(b, b2Body_GetAngularVelocity(b) + dw);
}

void PeriodicImages::after_step() {
  pose_.resize(ghosts_.size());
  for (const int i : e_.rods_in_body_order())
    pose_[size_t(i)].p = b2Body_GetPosition(e_.body[size_t(i)]);
  for (size_t i = 0; i < ghosts_.size(); ++i) {
    b2Vec2 c = pose_[i].p;
    if (!ghosts_[i].empty() && !tied_[i]) {
      merge(int(i));  // may move the rod
      c = b2Body_GetPosition(e_.body[i]);
    }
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
                              ShapeTag{Material::Rod, true, i}, false);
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
  const float damping = b2Body_GetLinearDamping(real);
  for (auto& g : gs) {
    b2Body_SetMassData(g.body, md);
    b2Body_SetLinearDamping(g.body, damping);  // every copy damped as the rod
    b2Body_SetAngularDamping(g.body, damping);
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
  tied_[size_t(i)] = 1;
}

void PeriodicImages::untie(int i) {
  const b2MassData md{float(e_.mass[size_t(i)]), {0.0f, 0.0f}, float(e_.inertia[size_t(i)])};
  b2Body_SetMassData(e_.body[size_t(i)], md);
  for (auto& g : ghosts_[size_t(i)]) {
    if (B2_IS_NON_NULL(g.joint) && b2Joint_IsValid(g.joint)) b2DestroyJoint(g.joint);
    g.joint = b2_nullJointId;
    b2Body_SetMassData(g.body, md);
    b2Body_SetLinearDamping(g.body, 0.0f);  // free flight is then exactly c0 + h v0
    b2Body_SetAngularDamping(g.body, 0.0f);
  }
  tied_[size_t(i)] = 0;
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
    untie(i);
    return;
  }
  // The image becomes the rod where it stands, with its contacts' pose: an
  // untied image misses that step's response of the rod's own side. Moving it
  // onto the rod's shifted pose instead was measured worse (dense noisy box,
  // seams at p90 0.27 against 0.025 mm), and is left for a later look.
  const b2BodyId nb = gs[k].body;
  b2Body_SetLinearDamping(nb, b2Body_GetLinearDamping(old));
  b2Body_SetAngularDamping(nb, b2Body_GetAngularDamping(old));
  e_.body[size_t(i)] = nb;
  e_.body_order_stale = true;
  gs[k].body = old;
  retag(nb, false);
  retag(old, true);
  for (auto& g : gs) {
    g.sx -= wx;
    g.sy -= wy;
  }
  // The old body lies -w box lengths from the new one (not w - w = 0: a ghost
  // with no shift would sit on the rod, double its contacts and never be
  // dropped).
  gs[k].sx = -wx;
  gs[k].sy = -wy;
  // The new real body keeps the rod's damping; the roles (and joints) are
  // set again from scratch.
  if (tied_[size_t(i)]) {
    tie(i);
  } else {
    untie(i);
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
