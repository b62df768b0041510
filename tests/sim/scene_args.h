// Builds a Scene from command-line words, exactly as `abrods` would.
#pragma once

#include <string>
#include <vector>

#include "scene.h"

namespace abrods::testing {

inline Scene scene_from(std::vector<std::string> args) {
  args.insert(args.begin(), "abrods");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  return *parse_scene(int(argv.size()), argv.data());
}

}  // namespace abrods::testing
