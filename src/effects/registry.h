// The effect styles. Each make_* returns nullptr when the scene does not call
// for that effect, so it is never constructed and costs nothing.
#pragma once

#include <memory>

#include "effect.h"

namespace abrods {
std::unique_ptr<Effect> make_trap(const Scene&);
std::unique_ptr<Effect> make_walls(const Scene&);
std::unique_ptr<Effect> make_propulsion(const Scene&);
std::unique_ptr<Effect> make_rotational_diffusion(const Scene&);
std::unique_ptr<Effect> make_translational_diffusion(const Scene&);
std::unique_ptr<Effect> make_kick_noise(const Scene&);
std::unique_ptr<Effect> make_shuffling(const Scene&);
std::unique_ptr<Effect> make_run_and_tumble(const Scene&);
}  // namespace abrods
