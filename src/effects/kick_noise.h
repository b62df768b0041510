// The paper's rotational noise, reduced to 2D: at each impact with the
// vibrating base or lid a rod gets the angular velocity omega = s epsilon v_rel,
// s = +-1 with equal probability, kept until the next impact. Impacts come
// once per drive cycle, T = 1/f; v_rel is the plate's speed, a0 2 pi f with
// a0 = Gamma g / (2 pi f)^2 ("peak"), or a0 2 pi f |sin phi| at a uniformly
// random phase phi ("phase"). The turns of successive cycles are independent
// with variance epsilon^2 <v_rel^2> T^2, so at times >> T the orientation
// diffuses with D_r = epsilon^2 <v_rel^2> / (2 f). docs/noise-models.md.
#pragma once

#include "scene.h"

namespace abrods {

inline constexpr double kGravityCmPerS2 = 980.665;

// a0 2 pi f = Gamma g / (2 pi f), the plate's peak speed (cm/s).
double kick_plate_speed(const SpeciesDef& s);
// <v_rel^2> over impacts (cm^2/s^2): the peak speed squared, or half of it.
double kick_mean_square_speed(const SpeciesDef& s);
// The effective rotational diffusion coefficient of the kicks (1/s).
double kick_rot_diffusion(const SpeciesDef& s);

}  // namespace abrods
