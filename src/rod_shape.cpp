#include "rod_shape.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "keys/catalog.h"
#include "scene.h"
#include "units.h"

namespace abrods {
namespace {
// RodKind's names, in its order; the shape key's choice after them is the rt preset.
constexpr const char* kKindNames[] = {"tapered", "bullet", "stepped", "rounded"};
constexpr long long kRtChoice = 4;
}  // namespace

KeyGroup rod_shape_keys() {
  KeyGroup g("Rod outline", "rod_shape.cpp");
  g.keys = {
      // First in the table: the rt preset resets the sizes, which may follow.
      Key::choice("shape", {kKindNames[0], kKindNames[1], kKindNames[2], kKindNames[3], "rt"},
                  "tapered",
                  "rod outline: tapered (linear taper); bullet (full width, then a nose); "
                  "stepped; rounded (the paper's simulated rod: shrinking discs, as their "
                  "rounded hull); rt (the R&T rod: 3.5 mm, stepped)")
          .to_species(
              [](SpeciesDef& s, const KeyValue& v) {
                if (v.integer == kRtChoice)
                  s.shape = rt_rod_shape();
                else
                  s.shape.kind = static_cast<RodKind>(v.integer);
              },
              // rt is a preset: it reads back as its outline and sizes.
              [](const SpeciesDef& s) { return std::string(kKindNames[int(s.shape.kind)]); }),
      Key::number("length", "cm", "", "rod length (unset: the shape's own, 0.45; rt 0.35)")
          .range(0.01, 10)
          .to(&SpeciesDef::shape, &RodShapeDef::length_cm),
      Key::number("width", "cm", "",
                  "width at the blunt end, up to the length (unset: the shape's own, 0.11)")
          .range(0.005, 10)
          .to(&SpeciesDef::shape, &RodShapeDef::width_cm),
      Key::number("tip-width", "cm", "",
                  "width at the pointed end, up to the width (unset: the shape's own, 0.035; "
                  "rt 0.06)")
          .range(0.005, 10)
          .to(&SpeciesDef::shape, &RodShapeDef::tip_width_cm),
      Key::number("step", "1", "",
                  "bullet, stepped: the full-width part's share of the length (unset: 0.5)")
          .above(0.05)
          .below(0.95)
          .to(&SpeciesDef::shape, &RodShapeDef::step_fraction),
  };
  // The sizes' joint checks, and the outline's own, at the time the keys are read.
  g.check_species = [](const SpeciesDef& s, const std::string& prefix) {
    (void)make_rod_shape(s.shape, prefix);
  };
  return g;
}

RodShapeDef rt_rod_shape() {
  RodShapeDef d;
  d.kind = RodKind::kStepped;
  d.length_cm = 0.35;
  d.width_cm = 0.11;
  d.tip_width_cm = 0.06;
  d.step_fraction = 0.5;
  return d;
}

namespace {

constexpr double kPiShape = 3.14159265358979323846;

double polygon_area(const std::vector<Vec2d>& p, Vec2d* centroid) {
  double a = 0.0, cx = 0.0, cy = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2d& u = p[i];
    const Vec2d& v = p[(i + 1) % p.size()];
    const double cr = u.x * v.y - v.x * u.y;
    a += cr;
    cx += (u.x + v.x) * cr;
    cy += (u.y + v.y) * cr;
  }
  a *= 0.5;
  if (centroid) *centroid = {cx / (6.0 * a), cy / (6.0 * a)};
  return a;
}

[[noreturn]] void bad(const std::string& key, const std::string& range, double value) {
  std::ostringstream os;
  os << "--" << key << " = " << value << " is out of range: " << range;
  scene_fail(os.str());
}

}  // namespace

RodShape make_rod_shape(const RodShapeDef& def, const std::string& prefix) {
  if (!(def.length_cm >= 0.01 && def.length_cm <= 10.0))
    bad(prefix + "length", "0.01 to 10 cm", def.length_cm);
  if (!(def.width_cm >= 0.005 && def.width_cm <= def.length_cm))
    bad(prefix + "width", "0.005 cm up to the rod's length", def.width_cm);
  if (!(def.tip_width_cm >= 0.005 && def.tip_width_cm <= def.width_cm))
    bad(prefix + "tip-width", "0.005 cm up to the rod's width", def.tip_width_cm);

  const double l = units::to_internal(def.length_cm);
  const double w = units::to_internal(def.width_cm);
  const double t = units::to_internal(def.tip_width_cm);
  const double x0 = -0.5 * l, x1 = 0.5 * l;

  RodShape s;
  s.length = l;
  s.width = w;
  s.min_width = t;
  if (def.kind == RodKind::kTapered) {
    s.pieces.push_back({{x0, -0.5 * w}, {x1, -0.5 * t}, {x1, 0.5 * t}, {x0, 0.5 * w}});
  } else if (def.kind == RodKind::kStepped || def.kind == RodKind::kBullet) {
    if (!(def.step_fraction > 0.05 && def.step_fraction < 0.95))
      bad(prefix + "step", "0.05 < step < 0.95 (thick part's share of the length)",
          def.step_fraction);
    const double xs = x0 + def.step_fraction * l;
    if (def.kind == RodKind::kStepped) {
      s.pieces.push_back({{x0, -0.5 * w}, {xs, -0.5 * w}, {xs, 0.5 * w}, {x0, 0.5 * w}});
      s.pieces.push_back({{xs, -0.5 * t}, {x1, -0.5 * t}, {x1, 0.5 * t}, {xs, 0.5 * t}});
    } else {  // full width behind xs, a pointed nose in front: still convex
      s.pieces.push_back({{x0, -0.5 * w},
                          {xs, -0.5 * w},
                          {x1, -0.5 * t},
                          {x1, 0.5 * t},
                          {xs, 0.5 * w},
                          {x0, 0.5 * w}});
    }
  } else if (def.kind == RodKind::kRounded) {
    // The discs' hull is the Minkowski sum of the tip disc (radius r) and the
    // hull of discs of radius R - r at the rear centre and 0 at the front
    // centre: a polygon (the rear arc at five points) rounded by r.
    const double big = 0.5 * w, r = 0.5 * t;
    const double xa = x0 + big, xb = x1 - r;
    std::vector<Vec2d> core;
    for (int k = 0; k < 5; ++k) {
      const double phi = 0.5 * kPiShape + kPiShape * k / 4.0;
      core.push_back({xa + (big - r) * std::cos(phi), (big - r) * std::sin(phi)});
    }
    core.push_back({xb, 0.0});
    s.pieces.push_back(core);
    s.rounding = r;
  }

  // Recentre on the centroid so that Box2D rotates the rod about its own
  // centre of mass and the body origin is the rod's position.
  double area = 0.0, cx = 0.0, cy = 0.0;
  if (s.rounding > 0.0) {
    // The core widened by r (a convex polygon, counter-clockwise): the core,
    // an r-wide strip outside each edge, and a sector of radius r at each
    // corner, the sectors' angles adding up to 2 pi. Area and centroid are
    // sums over these parts.
    const double r = s.rounding;
    const auto& core = s.pieces[0];
    const size_t n = core.size();
    Vec2d c;
    const double a_core = polygon_area(core, &c);
    area = a_core;
    cx = a_core * c.x;
    cy = a_core * c.y;
    auto normal = [&](size_t k) {  // outward unit normal of edge k -> k+1
      const Vec2d a = core[k], b = core[(k + 1) % n];
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      return Vec2d{(b.y - a.y) / len, -(b.x - a.x) / len};
    };
    for (size_t k = 0; k < n; ++k) {
      const Vec2d a = core[k], b = core[(k + 1) % n], nk = normal(k);
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      area += len * r;
      cx += len * r * (0.5 * (a.x + b.x) + 0.5 * r * nk.x);
      cy += len * r * (0.5 * (a.y + b.y) + 0.5 * r * nk.y);
      const Vec2d np = normal((k + n - 1) % n);  // the corner at a, between edges k-1 and k
      const double alpha = std::atan2(np.x * nk.y - np.y * nk.x, np.x * nk.x + np.y * nk.y);
      const double bis = std::hypot(np.x + nk.x, np.y + nk.y);
      const double dist = 4.0 * r * std::sin(0.5 * alpha) / (3.0 * alpha);
      const double sector = 0.5 * alpha * r * r;
      area += sector;
      cx += sector * (a.x + dist * (np.x + nk.x) / bis);
      cy += sector * (a.y + dist * (np.y + nk.y) / bis);
    }
  } else {
    for (const auto& p : s.pieces) {
      Vec2d c;
      const double a = polygon_area(p, &c);
      area += a;
      cx += a * c.x;
      cy += a * c.y;
    }
  }
  cx /= area;
  cy /= area;
  for (auto& p : s.pieces)
    for (auto& v : p) {
      v.x -= cx;
      v.y -= cy;
      s.radius = std::max(s.radius, std::hypot(v.x, v.y) + s.rounding);
    }
  s.area = area;
  return s;
}

}  // namespace abrods
