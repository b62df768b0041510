// Conversions between the user's units (cm, s, degrees) and Box2D's.
//
// Box2D 2.4.1's tolerances are absolute: linear slop 0.005, polygon skin 0.01,
// at most 2 units of translation per step, objects best sized 0.1-10 units.
// One internal length unit is 1 mm, so a 4.5 mm rod is 4.5 units long and
// 1.1 units wide: well inside that range, and the skin is 1 % of a rod width.
// Time stays in seconds. Nothing outside the simulator ever sees internal units.
#pragma once

#include <cmath>

namespace abrods::units {

inline constexpr double kInternalPerCm = 10.0;
inline constexpr double kPi = 3.14159265358979323846;

inline constexpr double to_internal(double cm) { return cm * kInternalPerCm; }
inline constexpr double to_cm(double internal) { return internal / kInternalPerCm; }
inline constexpr double area_to_internal(double cm2) {
  return cm2 * kInternalPerCm * kInternalPerCm;
}
inline constexpr double area_to_cm2(double internal) {
  return internal / (kInternalPerCm * kInternalPerCm);
}
inline constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

}  // namespace abrods::units
