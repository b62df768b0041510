#include "cli.h"

#include <boost/program_options.hpp>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace po = boost::program_options;

namespace abrods::theory {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Every scale is bounded on both sides by finite numbers far beyond any rod
// or trap (1e-12 to 1e12 in cm, s, erg), so that its powers (v^2, theta^alpha,
// t_end * points) stay finite doubles: a result is never inf or NaN.
constexpr double kTiny = 1e-12;
constexpr double kHuge = 1e12;

Flag num(const std::string& name, const std::string& unit, const std::string& def, double lo,
         double hi, bool lo_open, bool hi_open, const std::string& help, bool allow_inf = false) {
  return {name, unit, def, lo, hi, lo_open, hi_open, allow_inf, false, false, help};
}
Flag str(const std::string& name, const std::string& def, const std::string& help) {
  return {name, "", def, 0, 0, false, false, false, true, false, help};
}
Flag sw(const std::string& name, const std::string& help) {
  return {name, "", "", 0, 0, false, false, false, true, true, help};
}
}  // namespace

const std::vector<Flag>& all_flags() {
  static const std::vector<Flag> flags = {
      num("phi", "", "0.1", 0, 1, true, false, "bulk rod area fraction"),
      num("v", "cm/s", "0.34", kTiny, kHuge, false, false, "self-propulsion speed"),
      num("tau", "s", "0.16", kTiny, kHuge, false, false, "persistence (run) time"),
      num("deff", "cm^2/s", "1e-3", kTiny, kHuge, false, false, "escape diffusivity D_eff = M G"),
      num("alpha", "", "2", 0, 20, false, false,
          "wall-energy exponent: 2 with dislocations, 3 without (predict: both unless given)"),
      num("w", "cm", "0.11", kTiny, kHuge, false, false, "rod width"),
      num("ell", "cm", "0.45", kTiny, kHuge, false, false, "rod length (smectic layer spacing d)"),
      num("arm", "cm", "10*ell", kTiny, kInf, false, false, "trap arm length L; inf = unbounded",
          true),
      num("theta", "deg", "100", 0, 180, true, false, "trap opening angle, in DEGREES"),
      num("r0", "cm", "0.1", 0, kHuge, false, false, "initial aggregate size r(0)"),
      num("t-end", "s", "100", 0, kHuge, true, false, "integration time"),
      num("points", "", "11", 2, 1e6, false, false, "number of output times (integer)"),
      num("tol", "", "1e-10", 1e-14, 1e-2, false, false, "relative tolerance of the ODE solver"),
      num("supply", "", "1.2", 0, kInf, true, false,
          "phi_r/F = total rod area / trap area; inf = unlimited", true),
      num("supply-min", "", "1.01", 0, kHuge, true, false, "smallest phi_r/F of the sweep"),
      num("supply-max", "", "1000", 0, kHuge, true, false, "largest phi_r/F of the sweep"),
      num("radius", "cm", "1", 0, kHuge, false, false, "aggregate size r"),
      num("G", "erg", "1", 0, kHuge, false, false,
          "wall-energy prefactor in E = G theta^alpha r/w"),
      num("B", "erg/cm^2", "1", kTiny, kHuge, false, false, "2D layer-compression modulus"),
      num("K", "erg", "0.01", kTiny, kHuge, false, false, "2D bend modulus"),
      num("d", "cm", "ell", kTiny, kHuge, false, false, "smectic layer spacing"),
      num("mobility", "cm^2/(erg s)", "", 0, kHuge, false, false,
          "mobility M; if given, prints D_eff = M G"),
      num("noise-coef", "", "1", kTiny, kHuge, false, false,
          "fit, param=noise: D_r = coef * value^power (1/s)"),
      num("noise-power", "", "1", 0, 10, true, false, "fit, param=noise: see --noise-coef"),
      str("stepper", "rk8pd",
          "GSL odeiv2 stepper (rk2 rk4 rkf45 rkck rk8pd rk1imp rk2imp "
          "rk4imp bsimp msadams msbdf)"),
      str("csv", "", "fit: CSV with header param,value,thetac_deg,thetac_lo_deg,thetac_hi_deg"),
      sw("fit-alpha", "fit: fit alpha as well as D_eff"),
      num("level", "", "0.6827", 0, 1, true, true,
          "fit: confidence level of the thetac_lo/hi bounds (abrods-thetac writes 0.95): "
          "sigma = half-width / z, z the normal quantile (1 at 0.6827)"),
      str("errors", "symmetric",
          "fit: symmetric (sigma = the bounds' half-width) or asymmetric (the distance from "
          "thetac_deg to the bound on the model's side, for intervals not centred on their "
          "estimate)"),
      str("format", "text", "output format: text, csv or json"),
  };
  return flags;
}

const Flag& flag(const std::string& name) {
  for (const auto& f : all_flags())
    if (f.name == name) return f;
  throw std::logic_error("no flag --" + name);
}

std::string range_text(const Flag& f) {
  std::ostringstream o;
  auto n = [](double x) {
    std::ostringstream s;
    if (std::isinf(x))
      s << "inf";
    else
      s << x;
    return s.str();
  };
  const bool hi_inf = std::isinf(f.hi);
  o << (f.lo_open ? "(" : "[") << n(f.lo) << ", " << n(f.hi)
    << ((f.hi_open || (hi_inf && !f.allow_inf)) ? ")" : "]");
  if (!f.unit.empty()) o << " " << f.unit;
  return o.str();
}

double parse_number(const Flag& f, const std::string& text) {
  const std::string where = "--" + f.name + ": ";
  const std::string shown = text.size() > 80 ? text.substr(0, 80) + "..." : text;
  const bool inf_word = text == "inf" || text == "infinity";
  errno = 0;
  char* end = nullptr;
  const double x = inf_word ? kInf : std::strtod(text.c_str(), &end);
  // Decimal only: strtod alone would take hex ("0x1p-2"), "nan" and leading blanks.
  const bool decimal =
      !text.empty() && text.find_first_not_of("0123456789+-.eE") == std::string::npos;
  if ((!inf_word && (!decimal || end == text.c_str() || *end != '\0')) ||
      (std::isinf(x) && !f.allow_inf))
    throw UsageError(where + "'" + shown + "' is not a number; valid range " + range_text(f));
  if (errno == ERANGE)
    throw UsageError(where + shown + " is out of range; valid range " + range_text(f));
  const bool ok_lo = f.lo_open ? x > f.lo : x >= f.lo;
  const bool ok_hi = f.hi_open ? x < f.hi : x <= f.hi;
  if (!ok_lo || !ok_hi)
    throw UsageError(where + shown + " is out of range; valid range " + range_text(f));
  if (f.name == "points" && x != std::floor(x))
    throw UsageError(where + "'" + shown + "' is not an integer; valid range " + range_text(f));
  return x;
}

double Args::get(const std::string& n) const {
  auto it = num.find(n);
  if (it == num.end()) throw std::logic_error("flag --" + n + " has no value");
  return it->second;
}

std::string Args::get_str(const std::string& n) const {
  auto it = str.find(n);
  return it == str.end() ? "" : it->second;
}

namespace {
po::options_description describe(const std::vector<std::string>& accepted) {
  po::options_description d;
  d.add_options()("help,h", "print this help");
  for (const auto& name : accepted) {
    const Flag& f = flag(name);
    if (f.is_switch)
      d.add_options()(f.name.c_str(), f.help.c_str());
    else
      d.add_options()(f.name.c_str(), po::value<std::string>(), f.help.c_str());
  }
  return d;
}
}  // namespace

Args parse_args(const std::vector<std::string>& accepted, int argc, const char* const* argv,
                int first) {
  po::variables_map vm;
  try {
    std::vector<std::string> tokens(argv + first, argv + argc);
    po::store(po::command_line_parser(tokens).options(describe(accepted)).run(), vm);
  } catch (const po::error& e) {
    throw UsageError(std::string(e.what()) + "; see --help");
  }
  Args a;
  a.help = vm.count("help") > 0;
  for (const auto& name : accepted) {
    const Flag& f = flag(name);
    const bool given = vm.count(name) > 0;
    if (given) a.given.insert(name);
    if (f.is_switch) continue;
    if (f.is_string) {
      a.str[name] = given ? vm[name].as<std::string>() : f.def;
      continue;
    }
    if (given)
      a.num[name] = parse_number(f, vm[name].as<std::string>());
    else if (!f.def.empty()) {
      // Defaults such as "10*ell" depend on other flags; the command fills those in.
      char* end = nullptr;
      const double x = std::strtod(f.def.c_str(), &end);
      if (*end == '\0') a.num[name] = x;
    }
  }
  if (a.given.count("format")) {
    const std::string& fm = a.str["format"];
    if (fm != "text" && fm != "csv" && fm != "json")
      throw UsageError("--format: '" + fm + "' is not an output format; valid: text, csv, json");
  }
  return a;
}

std::string flags_help(const std::vector<std::string>& accepted) {
  std::ostringstream o;
  for (const auto& name : accepted) {
    const Flag& f = flag(name);
    std::string head = "  --" + f.name;
    if (!f.is_switch) head += " " + (f.is_string ? std::string("TEXT") : std::string("X"));
    o << head << std::string(head.size() < 22 ? 22 - head.size() : 1, ' ') << f.help;
    if (!f.is_string) o << "; " << range_text(f);
    if (!f.def.empty()) o << "; default " << f.def;
    o << "\n";
  }
  return o.str();
}

}  // namespace abrods::theory
