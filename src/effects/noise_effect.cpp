#include "effects/noise_effect.h"

#include "sim.h"

namespace abrods {

KeyedRng NoiseEffect::draws(const Sim& sim, size_t i) const {
  return KeyedRng(key_, uint32_t(i), uint64_t(sim.steps()));
}

void NoiseEffect::set_key(const Sim& sim) { key_ = sim.rng_key(name()); }

}  // namespace abrods
