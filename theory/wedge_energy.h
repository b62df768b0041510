// Energy of the smectic tilt wall down the bisector of the trapped aggregate (2D, CGS units).
// Derivations are in docs/theory.md, "Smectic-wedge energy".
#pragma once

namespace abrods::theory {

// E = G theta^alpha r / w (erg): the paper's form; G in erg, r and w in cm, theta in radians.
double wedge_energy(double G, double theta, double alpha, double r, double w);

// Penetration length lambda = sqrt(K / B) (cm); K in erg, B in erg/cm^2 (2D moduli).
double penetration_length(double B, double K);

// Curvature wall, no dislocations: gamma_3 = B lambda theta^3 / 12 (erg/cm), from minimising
// the rotationally invariant smectic energy across the wall; valid for theta << 1.
double curvature_wall_tension(double B, double K, double theta);

// Wall relieved by edge dislocations (spacing d/theta): the layers turn through theta within one
// layer spacing, gamma_2 = K theta^2 / (2 d) (erg/cm). A model, see docs/theory.md.
double dislocation_wall_tension(double K, double d, double theta);

// The prefactors G in E = G theta^alpha r / w that the two walls imply (erg).
double curvature_wall_G(double B, double K, double w);
double dislocation_wall_G(double K, double d, double w);

// Angle above which the dislocation wall is cheaper: 6 lambda / d (radians).
double wall_crossover_angle(double B, double K, double d);

}  // namespace abrods::theory
