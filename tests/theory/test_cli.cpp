#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "cli.h"
#include "commands.h"

using namespace abrods::theory;

namespace {
Args parse(const std::string& cmd, std::vector<const char*> argv) {
  argv.insert(argv.begin(), "thetac-predict");
  for (const auto& c : commands())
    if (c.name == cmd) return parse_args(c.flags, static_cast<int>(argv.size()), argv.data(), 1);
  throw std::logic_error("no command " + cmd);
}

std::string run(const std::string& cmd, std::vector<const char*> argv, Format f) {
  const Args a = parse(cmd, std::move(argv));
  for (const auto& c : commands())
    if (c.name == cmd) {
      std::ostringstream o;
      render(c.run(a), f, o);
      return o.str();
    }
  return "";
}
}  // namespace

TEST(Cli, NumbersAndRanges) {
  EXPECT_DOUBLE_EQ(parse_number(flag("phi"), "0.25"), 0.25);
  EXPECT_DOUBLE_EQ(parse_number(flag("theta"), "180"), 180);
  EXPECT_THROW(parse_number(flag("theta"), "180.0001"), UsageError);
  EXPECT_THROW(parse_number(flag("theta"), "0"), UsageError);
  EXPECT_THROW(parse_number(flag("phi"), "0.1x"), UsageError);
  EXPECT_THROW(parse_number(flag("phi"), "nan"), UsageError);
  EXPECT_THROW(parse_number(flag("v"), "inf"), UsageError);
  EXPECT_THROW(parse_number(flag("deff"), "1e999"), UsageError);
  EXPECT_TRUE(std::isinf(parse_number(flag("arm"), "inf")));
  try {
    parse_number(flag("tau"), "-2");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--tau"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("[1e-12, 1e+12] s"), std::string::npos);
  }
}

TEST(Cli, DefaultsAndOverrides) {
  const Args a = parse("predict", {"--v", "0.5"});
  EXPECT_DOUBLE_EQ(a.get("v"), 0.5);
  EXPECT_DOUBLE_EQ(a.get("phi"), 0.1);
  EXPECT_TRUE(a.has("v"));
  EXPECT_FALSE(a.has("phi"));
  EXPECT_THROW(parse("predict", {"--theta", "10"}), UsageError);  // not a predict flag
}

TEST(Cli, MachineOutputHasNoNonFinite) {
  for (Format f : {Format::kCsv, Format::kJson, Format::kText}) {
    const std::string o = run("ode", {"--theta", "30", "--r0", "0"}, f);
    EXPECT_EQ(o.find("nan"), std::string::npos) << o;
    EXPECT_EQ(o.find("inf"), std::string::npos) << o;
  }
  const std::string csv = run("predict", {"--alpha", "3"}, Format::kCsv);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "alpha,thetac_rad,thetac_deg,ratio,phi_c_mips,capture_width_cm");
}

TEST(Cli, HelpListsEveryFlagWithDefault) {
  const std::string h = help_text();
  for (const auto& c : commands())
    for (const auto& f : c.flags) EXPECT_NE(h.find("--" + f), std::string::npos) << f;
  EXPECT_NE(h.find("in DEGREES"), std::string::npos);
  for (const auto& f : all_flags()) {
    bool used = false;
    for (const auto& c : commands())
      for (const auto& n : c.flags) used = used || n == f.name;
    EXPECT_TRUE(used) << "--" << f.name << " belongs to no subcommand";
  }
}

namespace {
double field(const std::string& text, const std::string& name) {
  const auto at = text.find("  " + name + " ");
  if (at == std::string::npos) return NAN;
  return std::stod(text.substr(text.find('=', at) + 1));
}
}  // namespace

// abrods-thetac's bounds are a 95 % interval: --level 0.95 reads their
// half-width as 1.96 sigma, which leaves the best fit where it was and
// multiplies chi^2 by 1.96^2.
TEST(Cli, FitLevelRescalesTheBounds) {
  const std::string path = testing::TempDir() + "fit_level.csv";
  {
    std::ofstream f(path);
    f << "param,value,thetac_deg,thetac_lo_deg,thetac_hi_deg\n"
      << "tau,0.04,36,34,38\ntau,0.16,55,53,57\ntau,0.64,90,88,92\n";
  }
  const std::string one = run("fit", {"--csv", path.c_str()}, Format::kText);
  const std::string wide = run("fit", {"--csv", path.c_str(), "--level", "0.95"}, Format::kText);
  const double z = 1.959963985;
  EXPECT_NEAR(field(wide, "deff"), field(one, "deff"), 1e-6 * field(one, "deff"));
  // Tolerances: the report's printed digits (chi2 6, deff_err 3) and the
  // solver's stopping tolerance.
  EXPECT_NEAR(field(wide, "chi2") / field(one, "chi2"), z * z, 1e-3 * z * z);
  EXPECT_NEAR(field(one, "deff_err") / field(wide, "deff_err"), z, 5e-3 * z);
  EXPECT_NE(wide.find("a 95 % interval (sigma = half-width / 1.96)"), std::string::npos) << wide;
  const std::string asym =
      run("fit", {"--csv", path.c_str(), "--errors", "asymmetric"}, Format::kText);
  EXPECT_NE(asym.find("sigma = the distance to the bound on the model's side / 1)"),
            std::string::npos)
      << asym;
  EXPECT_THROW(run("fit", {"--csv", path.c_str(), "--errors", "skewed"}, Format::kText),
               UsageError);
  EXPECT_THROW(parse("fit", {"--csv", path.c_str(), "--level", "1"}), UsageError);
  EXPECT_THROW(parse("fit", {"--csv", path.c_str(), "--level", "0"}), UsageError);
}
