// Geometry queries at the exact current poses: may a rod be placed here, and
// how deep does every touching pair overlap. Box2D's own manifolds are from
// the start of the step (its substeps only estimate how they change), and a
// periodic image sits on its rod's image only until the next step; so every
// pair is recomputed here from the bodies' poses, each ghost replaced by its
// rod shifted by whole box lengths.
#include <algorithm>
#include <cmath>
#include <tuple>

#include "engine/box2d_internal.h"
#include "engine/periodic_images.h"

namespace abrods {
namespace {

// Deepest overlap (> 0) of a polygon with a shape at their poses; or the
// points with separation below `touch` when `points` is given.
void collide(const b2Polygon& poly, b2Transform xf, b2ShapeId other, b2Transform xo, float touch,
             std::vector<float>* points, float* deepest) {
  b2Manifold m{};
  switch (b2Shape_GetType(other)) {
    case b2_polygonShape: {
      const b2Polygon q = b2Shape_GetPolygon(other);
      m = b2CollidePolygons(&q, xo, &poly, xf);
      break;
    }
    case b2_chainSegmentShape: {
      const b2ChainSegment c = b2Shape_GetChainSegment(other);
      m = b2CollideSegmentAndPolygon(&c.segment, xo, &poly, xf);
      break;
    }
    case b2_segmentShape: {
      const b2Segment c = b2Shape_GetSegment(other);
      m = b2CollideSegmentAndPolygon(&c, xo, &poly, xf);
      break;
    }
    case b2_circleShape: {
      const b2Circle c = b2Shape_GetCircle(other);
      m = b2CollidePolygonAndCircle(&poly, xf, &c, xo);
      break;
    }
    default:
      return;
  }
  for (int k = 0; k < m.pointCount; ++k) {
    const float s = m.points[k].separation;
    if (points && s < touch) points->push_back(std::max(0.0f, -s));
    if (deepest) *deepest = std::max(*deepest, -s);
  }
}

bool collect(b2ShapeId s, void* hits) {
  static_cast<std::vector<b2ShapeId>*>(hits)->push_back(s);
  return true;
}

b2AABB aabb_of(const std::vector<b2Polygon>& polys, b2Transform xf) {
  b2AABB box = b2ComputePolygonAABB(&polys[0], xf);
  for (size_t k = 1; k < polys.size(); ++k)
    box = b2AABB_Union(box, b2ComputePolygonAABB(&polys[k], xf));
  return box;
}

}  // namespace

bool Engine::overlaps(const RodShape& shape, Vec2d p, double a, bool rods_too, int self) const {
  const Impl& e = *impl_;
  const auto& polys = e.polygons_of(&shape);
  const int images = def_.periodic ? 1 : 0;
  // An image can touch a rod inside the box while its centre is up to both
  // reaches beyond an edge (the rod inside may stick out that far).
  const double r = shape.radius + std::max(shape.radius, e.reach) + 0.05;
  for (int ix = -images; ix <= images; ++ix)
    for (int iy = -images; iy <= images; ++iy) {
      const Vec2d q{p.x + ix * def_.lx, p.y + iy * def_.ly};
      if (def_.periodic && (q.x < -r || q.x > def_.lx + r || q.y < -r || q.y > def_.ly + r))
        continue;
      const b2Transform xf{{float(q.x), float(q.y)}, rot_of(a)};
      std::vector<b2ShapeId> hits;
      b2QueryFilter filter = b2DefaultQueryFilter();
      filter.maskBits = rods_too ? (kStaticBits | kRodBits) : kStaticBits;
      b2World_OverlapAABB(e.world, aabb_of(polys, xf), filter, collect, &hits);
      for (b2ShapeId s : hits) {
        if (self >= 0 && ShapeTag::of(s).rod == self) continue;
        const b2Transform xo = b2Body_GetTransform(b2Shape_GetBody(s));
        float deepest = -INFINITY;
        for (const b2Polygon& poly : polys) collide(poly, xf, s, xo, 0.0f, nullptr, &deepest);
        if (deepest > 0.0f) return true;
      }
    }
  return false;
}

std::vector<ContactPoint> Engine::contacts() const {
  const Impl& e = *impl_;
  // Candidate pairs: rod, other rod (or -1 for static), image shift of the
  // other relative to the rod, and the static shape. Found from every body of
  // a rod (its ghosts included), then made unique.
  struct Pair {
    int a, b, sx, sy;
    b2ShapeId other;
    int sxa, sya;  // shift of rod a's image that met a static shape
  };
  std::vector<Pair> pairs;
  // Touching: closer than Box2D's linear slop at one unit per millimetre, a
  // fixed 0.005 mm, so that the statistics do not move with the length units.
  const float touch = 0.005f;
  auto query_body = [&](int rod, b2BodyId body, int sxa, int sya) {
    b2ShapeId shapes[8];
    const int n = b2Body_GetShapes(body, shapes, 8);
    for (int k = 0; k < n; ++k) {
      std::vector<b2ShapeId> hits;
      b2World_OverlapAABB(e.world, b2Shape_GetAABB(shapes[k]), b2DefaultQueryFilter(), collect,
                          &hits);
      for (b2ShapeId s : hits) {
        if (B2_ID_EQUALS(b2Shape_GetBody(s), body)) continue;
        const ShapeTag t = ShapeTag::of(s);
        if (t.material != Material::Rod) {
          pairs.push_back({rod, -1, 0, 0, s, sxa, sya});
          continue;
        }
        if (t.rod == rod) continue;
        // The other body's image shift relative to its rod, in box lengths.
        int sx = 0, sy = 0;
        if (t.ghost) {
          const b2Vec2 d = b2Sub(b2Body_GetPosition(b2Shape_GetBody(s)),
                                 b2Body_GetPosition(e.body[size_t(t.rod)]));
          sx = int(std::lround(d.x / def_.lx));
          sy = int(std::lround(d.y / def_.ly));
        }
        // Relative shift of b's image seen from a's real body.
        int rx = sx - sxa, ry = sy - sya;
        int a = rod, b = t.rod;
        if (a > b) {
          std::swap(a, b);
          rx = -rx;
          ry = -ry;
        }
        pairs.push_back({a, b, rx, ry, b2_nullShapeId, 0, 0});
      }
    }
  };
  for (size_t i = 0; i < e.body.size(); ++i) {
    query_body(int(i), e.body[i], 0, 0);
    if (e.periodic)
      e.periodic->for_each_ghost(
          int(i), [&](b2BodyId g, int sx, int sy) { query_body(int(i), g, sx, sy); });
  }
  auto key = [](const Pair& p) {
    return std::make_tuple(p.a, p.b, p.sx, p.sy, p.other.index1, p.sxa, p.sya);
  };
  std::sort(pairs.begin(), pairs.end(),
            [&](const Pair& x, const Pair& y) { return key(x) < key(y); });
  pairs.erase(std::unique(pairs.begin(), pairs.end(),
                          [&](const Pair& x, const Pair& y) { return key(x) == key(y); }),
              pairs.end());

  std::vector<ContactPoint> out;
  std::vector<float> depths;
  for (const Pair& p : pairs) {
    const auto& pa = e.polygons(p.a);
    b2Transform xa = e.pose(p.a);
    depths.clear();
    if (p.b < 0) {
      xa.p = b2Add(xa.p, b2Vec2{float(p.sxa * def_.lx), float(p.sya * def_.ly)});
      const b2Transform xo = b2Body_GetTransform(b2Shape_GetBody(p.other));
      for (const b2Polygon& poly : pa) collide(poly, xa, p.other, xo, touch, &depths, nullptr);
    } else {
      const auto& pb = e.polygons(p.b);
      b2Transform xb = e.pose(p.b);
      xb.p = b2Add(xb.p, b2Vec2{float(p.sx * def_.lx), float(p.sy * def_.ly)});
      for (const b2Polygon& q : pb)
        for (const b2Polygon& poly : pa) {
          const b2Manifold m = b2CollidePolygons(&poly, xa, &q, xb);
          for (int k = 0; k < m.pointCount; ++k)
            if (m.points[k].separation < touch)
              depths.push_back(std::max(0.0f, -m.points[k].separation));
        }
    }
    const bool image = p.sx != 0 || p.sy != 0 || p.sxa != 0 || p.sya != 0;
    for (float d : depths) out.push_back({double(d), p.b >= 0, p.a, p.b, image});
  }
  return out;
}

}  // namespace abrods
