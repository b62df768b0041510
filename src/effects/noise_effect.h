// The common frame of a per-step noise effect: it acts before each step in
// the noise stage (after the drive), writes its requests into Rods::push, and
// draws its random numbers from a stream keyed by (seed, its name, rod, step).
#pragma once

#include "effect.h"
#include "keyed_rng.h"
#include "scene.h"

namespace abrods {

class NoiseEffect : public Effect {
 public:
  int stage() const override { return kNoise; }
  bool acts_before_step() const override { return true; }

 protected:
  // Rod i's draws at the coming step (step numbers count from 0).
  KeyedRng draws(const Sim& sim, size_t i) const;
  // Rod i's draws before the first step, for initial states.
  KeyedRng initial_draws(size_t i) const { return KeyedRng(key_, uint32_t(i), ~uint64_t(0)); }
  void set_key(const Sim& sim);

  uint64_t key_ = 0;
};

// Whether any species of the scene calls for an effect.
template <class Pred>
bool any_species(const Scene& sc, Pred calls_for) {
  for (const auto& s : sc.species)
    if (calls_for(s)) return true;
  return false;
}

}  // namespace abrods
