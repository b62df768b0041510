// Physical inputs of the trapping theory, in cm and s (the paper's units).
#pragma once

#include <cmath>

namespace abrods::theory {

constexpr double kPi = 3.14159265358979323846;

inline double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

// Defaults are the estimates of Kumar et al., PRE 99, 032605 (2019).
struct Params {
  double phi = 0.1;     // bulk area fraction, dimensionless
  double v = 0.34;      // self-propulsion speed, cm/s
  double tau = 0.16;    // persistence (run) time, s
  double deff = 1e-3;   // collective escape diffusivity D_eff = M G, cm^2/s
  double alpha = 2.0;   // wall-energy exponent: 2 with dislocations, 3 without
  double w = 0.11;      // rod width, cm
  double ell = 0.45;    // rod length, cm
  double arm = 4.5;     // trap arm length L, cm (paper: L = 10 ell)
  double supply = 1.2;  // phi_r / F = total rod area / trap area; inf = unlimited
};

}  // namespace abrods::theory
