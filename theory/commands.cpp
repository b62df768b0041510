#include "commands.h"

#include <cmath>
#include <sstream>

#include "aggregate_ode.h"
#include "closed_form.h"
#include "command_params.h"

namespace abrods::theory {

Report run_predict(const Args& a);
Report run_ode(const Args& a);

const std::vector<Command>& commands() {
  static const std::vector<std::string> phys = {"phi", "v", "tau", "deff", "alpha", "w", "ell"};
  auto with = [](std::vector<std::string> base, const std::vector<std::string>& more) {
    base.insert(base.end(), more.begin(), more.end());
    base.push_back("format");
    return base;
  };
  static const std::vector<Command> c = {
      {"predict", "thetac-predict [predict] [flags]",
       "theta_c for alpha = 2 and 3 (or --alpha), phi_c = w/(v tau), capture width v tau",
       with(phys, {"arm"}), run_predict},
      {"ode", "thetac-predict ode --theta DEG [--r0 CM --t-end S ...]",
       "r(t) of the infinite trap, numerical beside exact, collapse time t* with its error",
       with(phys, {"theta", "r0", "t-end", "points", "stepper", "tol"}), run_ode},
  };
  return c;
}

std::string help_text() {
  std::ostringstream o;
  o << "thetac-predict: continuum theory of active polar rods trapped in a V-shaped wedge\n"
       "(Kumar et al., PRE 99, 032605, 2019). Lengths in cm, times in s, --theta in degrees.\n"
       "Bad input exits with status 2 and one line on stderr naming the flag.\n";
  for (const auto& c : commands()) {
    o << "\n" << c.usage << "\n  " << c.summary << "\n";
    o << flags_help(c.flags);
  }
  return o.str();
}

}  // namespace abrods::theory
