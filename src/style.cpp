#include "style.h"

#include <algorithm>
#include <stdexcept>

namespace abrods {
namespace {

// Filled during static initialisation, from each style's file; a function's
// static so that it exists before the first style registers.
std::vector<Style>& registry() {
  static std::vector<Style> r;
  return r;
}

}  // namespace

bool register_style(Style style) {
  auto& r = registry();
  for (const Style& s : r)
    if (s.name == style.name || s.order == style.order)
      throw std::logic_error("style " + style.name + " registered twice, or at the order of " +
                             s.name);
  r.push_back(std::move(style));
  std::stable_sort(r.begin(), r.end(),
                   [](const Style& a, const Style& b) { return a.order < b.order; });
  return true;
}

const std::vector<Style>& styles() { return registry(); }

}  // namespace abrods
