#include "wedge_energy.h"

#include <cmath>

namespace abrods::theory {

double wedge_energy(double G, double theta, double alpha, double r, double w) {
  return G * std::pow(theta, alpha) * r / w;
}

double penetration_length(double B, double K) { return std::sqrt(K / B); }

double curvature_wall_tension(double B, double K, double theta) {
  return B * penetration_length(B, K) * theta * theta * theta / 12.0;
}

double dislocation_wall_tension(double K, double d, double theta) {
  return K * theta * theta / (2.0 * d);
}

double curvature_wall_G(double B, double K, double w) {
  return B * penetration_length(B, K) * w / 12.0;
}

double dislocation_wall_G(double K, double d, double w) { return K * w / (2.0 * d); }

double wall_crossover_angle(double B, double K, double d) {
  return 6.0 * penetration_length(B, K) / d;
}

}  // namespace abrods::theory
