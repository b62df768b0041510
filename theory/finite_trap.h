// A finite trap fed by a finite supply of rods (docs/theory.md, "Finite trap and finite supply").
//
// The aggregate is a sector of radius r and opening theta, area A = r^2 theta / 2, inside the
// triangular trap of area A_t = L^2 sin(theta) / 2. It is full when A = A_t, i.e. at
// r_full = L sqrt(sin(theta)/theta) <= L. The box holds rods of total area S A_t, S = phi_r/F;
// with no aggregate they cover the fraction phi of the box, so A_box = S A_t / phi. The free
// rods spread over the area the aggregate leaves: phi_bulk(A) = (S A_t - A) / (A_box - A).
#pragma once

#include <vector>

#include "area_integrator.h"
#include "params.h"

namespace abrods::theory {

struct FiniteTrap {
  Params p;      // p.phi is the bulk fraction before any rod is trapped; p.supply = S
  double theta;  // radians

  double trap_area() const;              // A_t, cm^2 (inf if L is)
  double full_radius() const;            // r_full, cm
  double bulk_phi(double area) const;    // phi_bulk(A); phi when S or L is infinite
  double area_rate(double u) const;      // d(r^2)/dt at u = r^2, cm^2/s
  double efficiency(double u) const;     // eta = A / A_t
  double saturation_efficiency() const;  // closed-form eta at t -> inf, in [0, 1]
};

// The angle below which the trap fills completely:
// theta_fill = (phi_full v^2 tau / D_eff)^(1/(1+alpha)), phi_full = phi (S-1)/(S-phi);
// 0 when S <= 1 (too few rods to fill the trap ever); theta_c of the infinite trap as S -> inf.
double fill_angle(const Params& p);

struct TrapSolution : SolveSummary {
  std::vector<double> t, r, eta, phi_bulk;
};

TrapSolution solve_trap(const FiniteTrap& trap, double r0, const std::vector<double>& times,
                        const SolverOptions& opt);

}  // namespace abrods::theory
