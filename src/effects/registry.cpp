#include <algorithm>

#include "effect.h"
#include "style.h"

namespace abrods {

std::vector<std::unique_ptr<Effect>> make_effects(const Scene& scene) {
  std::vector<std::unique_ptr<Effect>> out;
  for (const Style& s : styles())
    if (s.make_effect)
      if (auto e = s.make_effect(scene)) out.push_back(std::move(e));
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a->stage() < b->stage(); });
  return out;
}

}  // namespace abrods
