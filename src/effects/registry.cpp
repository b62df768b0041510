#include "effects/registry.h"

#include <algorithm>

namespace abrods {

std::vector<std::unique_ptr<Effect>> make_effects(const Scene& scene) {
  using Factory = std::unique_ptr<Effect> (*)(const Scene&);
  // The one place that lists the styles; adding an effect is one line here.
  static const Factory kFactories[] = {
      make_trap,
      make_walls,
      make_propulsion,
      make_rotational_diffusion,
      make_translational_diffusion,
      make_kick_noise,
      make_shuffling,
      make_run_and_tumble,
  };
  std::vector<std::unique_ptr<Effect>> out;
  for (Factory f : kFactories)
    if (auto e = f(scene)) out.push_back(std::move(e));
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a->stage() < b->stage(); });
  return out;
}

}  // namespace abrods
