// How far rods overlap each other and the trap and walls, at the exact poses
// (Engine::contacts): the measure of contact accuracy. As time-series columns
// (output.overlaps = true: overlap_p90[mm], overlap_max[mm], touching[points],
// one narrow-phase pass per sample) and as a function for the report and tests.
#pragma once

#include <memory>
#include <vector>

#include "observables/observable.h"

namespace abrods {

class Sim;

struct OverlapStats {
  std::vector<double> depths;  // every touching point's depth, sorted (internal units)
  // The points of pairs that meet through a periodic image (across a seam),
  // sorted: where the image scheme, not the solver, sets the depth.
  std::vector<double> seam_depths;
  double rod_rod_max = 0.0, fixed_max = 0.0;  // deepest rod-rod and rod-trap/wall
  // The depth at quantile q (0..1) by nearest rank below; 0 without contacts.
  double quantile(double q) const { return quantile_of(depths, q); }
  double seam_quantile(double q) const { return quantile_of(seam_depths, q); }
  static double quantile_of(const std::vector<double>& sorted, double q);
};

OverlapStats measure_overlaps(const Sim& sim);
std::unique_ptr<Observable> make_contact_overlap();

}  // namespace abrods
