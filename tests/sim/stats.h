// Sample mean and its standard error, for the statistical tests: each mean is
// compared with an exact value within 4 standard errors.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace abrods::testing {

struct Moments {
  double mean = 0.0, se = 0.0;
};

inline Moments moments(const std::vector<double>& x) {
  double s = 0.0, s2 = 0.0;
  for (double v : x) {
    s += v;
    s2 += v * v;
  }
  const double n = double(x.size());
  Moments m;
  m.mean = s / n;
  m.se = std::sqrt(std::max(0.0, s2 / n - m.mean * m.mean) / (n - 1.0));
  return m;
}

}  // namespace abrods::testing
