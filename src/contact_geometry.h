// Where two shapes in contact stand relative to each other right now.
//
// Box2D's own manifolds are computed before its solver moves the bodies, and
// a periodic image (ghost) body is only put back onto its rod's image before
// the next step. So the geometry of a contact after a step is recomputed
// here: from the bodies' current poses, with each ghost replaced by its rod
// shifted by whole box lengths. Both the overlap measurement and the contact
// projection see the same, exact, picture.
#pragma once

#include <box2d/box2d.h>

#include <functional>

namespace abrods {

class Sim;

// One side of a contact: the body that really moves (a ghost's rod) and the
// shift of the image the contact sees.
struct ContactSide {
  b2Body* body = nullptr;
  b2Vec2 shift{0.0f, 0.0f};
  const b2Shape* shape = nullptr;
  b2Transform pose() const;  // of the image, at the body's current pose
};

// A fresh manifold of the two shapes at their current poses (Box2D's
// narrow phase), with its world points and separations (< 0: overlap).
struct FreshContact {
  b2Manifold manifold;
  b2WorldManifold world;
  float min_separation() const;
};

// Calls f for every enabled contact whose shapes touch at their current
// poses, with its sides and fresh geometry (sensors and static pairs
// skipped); `wanted` may pass over pairs before their narrow phase.
using SidesFilter = std::function<bool(const ContactSide&, const ContactSide&)>;
using TouchingVisitor =
    std::function<void(b2Contact&, const ContactSide&, const ContactSide&, const FreshContact&)>;
void for_each_touching(const Sim& sim, const SidesFilter& wanted, const TouchingVisitor& f);
void for_each_touching(const Sim& sim, const TouchingVisitor& f);

}  // namespace abrods
