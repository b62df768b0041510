// Shared by the bench programs: the bench's own flags (--bench.KEY VALUE) are
// taken out of argv, and the rest goes to abrods' scene parser unchanged, so
// a bench scene is given exactly as an `abrods` command line.
#pragma once

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene.h"

namespace abrods::bench {

struct Args {
  std::map<std::string, std::string> own;  // --bench.KEY VALUE
  Scene scene;

  // A number, or a clear error naming --bench.KEY (not atof's silent 0).
  double num(const std::string& key, double fallback) const {
    auto it = own.find(key);
    if (it == own.end()) return fallback;
    try {
      size_t used = 0;
      const double x = std::stod(it->second, &used);
      if (used != it->second.size() || !std::isfinite(x)) throw std::invalid_argument(it->second);
      return x;
    } catch (const std::exception&) {
      throw SceneError("--bench." + key + " = '" + it->second + "' is not a number");
    }
  }
  std::string str(const std::string& key, const std::string& fallback) const {
    auto it = own.find(key);
    return it == own.end() ? fallback : it->second;
  }
};

inline Args parse_args(int argc, char** argv) {
  Args a;
  std::vector<const char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s.rfind("--bench.", 0) == 0 && i + 1 < argc) {
      a.own[s.substr(8)] = argv[++i];
    } else {
      rest.push_back(argv[i]);
    }
  }
  auto sc = parse_scene(int(rest.size()), rest.data());
  if (!sc) std::exit(0);
  a.scene = *sc;
  a.scene.output.quiet = true;
  return a;
}

// Resident memory from /proc/self/status, in KiB: "VmRSS" now, "VmHWM" peak.
inline long proc_status_kb(const char* field) {
  std::ifstream f("/proc/self/status");
  std::string key;
  long value = -1;
  while (f >> key) {
    if (key == std::string(field) + ":") {
      f >> value;
      return value;
    }
    std::getline(f, key);
  }
  return value;
}

}  // namespace abrods::bench
