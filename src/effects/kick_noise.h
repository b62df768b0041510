// The paper's rotational noise, reduced to 2D: at each impact with the
// vibrating base or lid a rod gets the angular velocity omega = s epsilon v_rel,
// s = +-1 with equal probability, kept until the next impact. Impacts come
// once per drive cycle, T = 1/f; v_rel is the plate's speed, a0 2 pi f with
// a0 = Gamma g / (2 pi f)^2 ("peak"), or a0 2 pi f |sin phi| at a uniformly
// random phase phi ("phase"). The turns of successive cycles are independent
// with variance epsilon^2 <v_rel^2> T^2, so at times >> T the orientation
// diffuses with D_r = epsilon^2 <v_rel^2> / (2 f). With kick-persistence
// tau_k the kicks add up and decay as exp(-t / tau_k) instead (shot noise
// filtered once): D_r = f epsilon^2 <v_rel^2> tau_k^2 / 2 and
// <(a(t) - a(0))^2> = 2 D_r (t - tau_k (1 - exp(-t / tau_k))). docs/noise-models.md.
#pragma once

#include "scene.h"

namespace abrods {

inline constexpr double kGravityCmPerS2 = 980.665;

// The kick noise's keys, per species (its table in kick_noise.cpp); read with
// species.configs.get<KickConfig>().
enum class KickSpeed { kPeak, kPhase };  // the order of kick-speed's choices
struct KickConfig {
  double epsilon = 0.0;          // cm^-1; 0 = off
  double drive_frequency = 0.0;  // Hz
  double gamma = 0.0;
  KickSpeed speed = KickSpeed::kPeak;
  double persistence = 0.0;  // s; 0 = held until the next impact, < 0 = friction
  double base_friction = 0.0, base_restitution = 0.0;
};

// a0 2 pi f = Gamma g / (2 pi f), the plate's peak speed (cm/s).
double kick_plate_speed(const SpeciesDef& s);
// <v_rel^2> over impacts (cm^2/s^2): the peak speed squared, or half of it.
double kick_mean_square_speed(const SpeciesDef& s);
// How long a kick's spin lasts (s): one drive period when held to the next
// impact, else kick-persistence.
double kick_persistence_time(const SpeciesDef& s);
// kick-persistence = friction: the largest spin an impact's friction can take
// off, per unit v_rel (cm^-1), 3 mu_b (1 + e_b) / l. Kicks with epsilon below
// it are stopped at the next impact (held kicks); above it they add up.
double kick_friction_epsilon(const SpeciesDef& s);
// The effective rotational diffusion coefficient of held or decaying kicks (1/s):
// D_r = f epsilon^2 <v_rel^2> tau_k^2 / 2 (= epsilon^2 <v_rel^2> / (2 f) when held).
double kick_rot_diffusion(const SpeciesDef& s);
// kick-persistence = friction, peak law, epsilon well above epsilon* (kick_friction_epsilon):
// the spin is a random walk of steps +-epsilon v0 per cycle with a drift epsilon* v0 toward 0.
// In its diffusive limit (diffusion D = (epsilon v0)^2 f / 2, drift mu = epsilon* v0 f) the
// spin's law is exp(-|omega| mu / D) and the orientation's D_r = 5 D^3 / mu^4, that is
//   D_r = (5/8) (v0^2 / f) epsilon^6 / epsilon*^4,
// with the spin correlated over (5/4) (epsilon / epsilon*)^2 cycles. Within a few percent of
// the measured D_r for epsilon >= 2 epsilon* (docs/noise-models.md); throws for the phase law.
double kick_friction_rot_diffusion(const SpeciesDef& s);

}  // namespace abrods
