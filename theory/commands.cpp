#include "commands.h"

#include <cmath>
#include <sstream>

namespace abrods::theory {

Report run_predict(const Args& a);
Report run_ode(const Args& a);
Report run_trap(const Args& a);
Report run_supply(const Args& a);
Report run_energy(const Args& a);
Report run_fit(const Args& a);

const std::vector<Command>& commands() {
  static const std::vector<std::string> phys = {"phi", "v", "tau", "deff", "alpha", "w", "ell"};
  auto with = [](std::vector<std::string> base, const std::vector<std::string>& more) {
    base.insert(base.end(), more.begin(), more.end());
    base.emplace_back("format");
    return base;
  };
  static const std::vector<Command> c = {
      {"predict", "thetac-predict [predict] [flags]",
       "theta_c for alpha = 2 and 3 (or --alpha), phi_c = w/(v tau), capture width v tau",
       with(phys, {"arm"}), run_predict},
      {"ode", "thetac-predict ode --theta DEG [--r0 CM --t-end S ...]",
       "r(t) of the infinite trap, numerical beside exact, collapse time t* with its error",
       with(phys, {"theta", "r0", "t-end", "points", "stepper", "tol"}), run_ode},
      {"trap", "thetac-predict trap --theta DEG [--arm CM --supply X ...]",
       "r(t) and eta(t) of a finite trap (r^2 theta/2 <= A_t) fed by a finite supply of rods",
       with(phys, {"arm", "supply", "theta", "r0", "t-end", "points", "stepper", "tol"}), run_trap},
      {"supply", "thetac-predict supply [--supply-min X --supply-max X --points N]",
       "the angle below which the trap fills, against phi_r/F",
       with(phys, {"supply-min", "supply-max", "points"}), run_supply},
      {"energy", "thetac-predict energy --theta DEG --radius CM [--G | --B --K --d]",
       "smectic tilt-wall energy: E = G theta^alpha r/w and from B, K, d (theta^3 and theta^2)",
       with({"alpha", "w", "ell"}, {"theta", "radius", "G", "B", "K", "d", "mobility"}),
       run_energy},
      {"fit", "thetac-predict fit --csv FILE [--fit-alpha] [flags for the fixed parameters]",
       "fit D_eff (and alpha) to simulated theta_c; predicted beside measured",
       with(phys, {"csv", "fit-alpha", "level", "errors", "noise-coef", "noise-power"}), run_fit},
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
