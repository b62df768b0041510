// A plain 2D vector in double precision: the rods' state outside the engine.
#pragma once

#include <cmath>

namespace abrods {

struct Vec2d {
  double x = 0.0, y = 0.0;
};

inline Vec2d operator+(Vec2d a, Vec2d b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2d operator-(Vec2d a, Vec2d b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2d operator*(double s, Vec2d a) { return {s * a.x, s * a.y}; }
inline Vec2d& operator+=(Vec2d& a, Vec2d b) {
  a.x += b.x;
  a.y += b.y;
  return a;
}
inline double dot(Vec2d a, Vec2d b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2d a, Vec2d b) { return a.x * b.y - a.y * b.x; }
inline double length(Vec2d a) { return std::hypot(a.x, a.y); }
inline Vec2d rotate(Vec2d a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}

}  // namespace abrods
