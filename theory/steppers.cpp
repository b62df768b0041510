#include "steppers.h"

#include <utility>

namespace abrods::theory {

namespace {
const std::vector<std::pair<std::string, const gsl_odeiv2_step_type*>>& table() {
  static const std::vector<std::pair<std::string, const gsl_odeiv2_step_type*>> t = {
      {"rk2", gsl_odeiv2_step_rk2},       {"rk4", gsl_odeiv2_step_rk4},
      {"rkf45", gsl_odeiv2_step_rkf45},   {"rkck", gsl_odeiv2_step_rkck},
      {"rk8pd", gsl_odeiv2_step_rk8pd},   {"rk1imp", gsl_odeiv2_step_rk1imp},
      {"rk2imp", gsl_odeiv2_step_rk2imp}, {"rk4imp", gsl_odeiv2_step_rk4imp},
      {"bsimp", gsl_odeiv2_step_bsimp},   {"msadams", gsl_odeiv2_step_msadams},
      {"msbdf", gsl_odeiv2_step_msbdf},
  };
  return t;
}
}  // namespace

const std::vector<std::string>& stepper_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& e : table()) n.push_back(e.first);
    return n;
  }();
  return names;
}

const gsl_odeiv2_step_type* stepper_by_name(const std::string& name) {
  for (const auto& e : table())
    if (e.first == name) return e.second;
  return nullptr;
}

bool stepper_needs_jacobian(const std::string& name) {
  return name == "rk1imp" || name == "rk2imp" || name == "rk4imp" || name == "bsimp" ||
         name == "msbdf";
}

}  // namespace abrods::theory
