// thetac-predict energy: the smectic tilt-wall energy of a trapped aggregate.
#include "command_params.h"
#include "commands.h"
#include "wedge_energy.h"

namespace abrods::theory {

Report run_energy(const Args& a) {
  const Params p = params_from(a);
  const double theta = theta_from(a);
  const double radius = a.get("radius");
  const double G = a.get("G"), B = a.get("B"), K = a.get("K");
  const double d = a.has("d") ? a.get("d") : p.ell;
  Report r;
  r.title = "smectic tilt wall down the bisector (2D; CGS: erg, cm)";
  r.add("theta", rad_to_deg(theta), "deg");
  r.add("radius", radius, "cm");
  r.add("E_G", wedge_energy(G, theta, p.alpha, radius, p.w), "erg (G theta^alpha r / w)");
  r.add("lambda", penetration_length(B, K), "cm (sqrt(K/B))");
  const double g3 = curvature_wall_tension(B, K, theta);
  const double g2 = dislocation_wall_tension(K, d, theta);
  r.add("gamma_curvature", g3, "erg/cm (B lambda theta^3 / 12)");
  r.add("E_curvature", g3 * radius, "erg");
  r.add("G_curvature", curvature_wall_G(B, K, p.w), "erg (alpha = 3)");
  r.add("gamma_dislocation", g2, "erg/cm (K theta^2 / (2 d))");
  r.add("E_dislocation", g2 * radius, "erg");
  r.add("G_dislocation", dislocation_wall_G(K, d, p.w), "erg (alpha = 2)");
  r.add("theta_cross", rad_to_deg(wall_crossover_angle(B, K, d)), "deg (6 lambda / d)");
  r.add_text("cheaper_wall", g2 < g3 ? "dislocation (theta^2)" : "curvature (theta^3)");
  if (a.has("mobility")) {
    const double M = a.get("mobility");
    r.add("deff_G", M * G, "cm^2/s (M G)");
    r.add("deff_curvature", M * curvature_wall_G(B, K, p.w), "cm^2/s");
    r.add("deff_dislocation", M * dislocation_wall_G(K, d, p.w), "cm^2/s");
  }
  return r;
}

}  // namespace abrods::theory
