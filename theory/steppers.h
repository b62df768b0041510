// GSL odeiv2 stepper types by the names the CLI and the benchmark use.
#pragma once

#include <gsl/gsl_odeiv2.h>

#include <string>
#include <vector>

namespace abrods::theory {

// Every odeiv2 stepper, in GSL's documentation order.
const std::vector<std::string>& stepper_names();

// nullptr when the name is not a GSL stepper.
const gsl_odeiv2_step_type* stepper_by_name(const std::string& name);

// True for the steppers that call the Jacobian.
bool stepper_needs_jacobian(const std::string& name);

}  // namespace abrods::theory
