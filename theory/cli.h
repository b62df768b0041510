// Command-line flags of thetac-predict: one table gives each flag's unit, default and valid
// range, so parsing, range checks and --help cannot disagree.
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace abrods::theory {

// Bad input: main prints what() as one line on stderr and exits with status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Flag {
  std::string name;  // without the leading "--"
  std::string unit;
  std::string def;  // default as text; "" = none (required, or absent unless given)
  double lo, hi;    // valid range for numbers
  bool lo_open, hi_open;
  bool allow_inf;
  bool is_string;  // string flags skip the numeric checks
  bool is_switch;  // takes no value
  std::string help;
};

const std::vector<Flag>& all_flags();
const Flag& flag(const std::string& name);

struct Args {
  std::map<std::string, double> num;
  std::map<std::string, std::string> str;
  std::set<std::string> given;  // flags the user typed (not defaulted)
  bool help = false;
  double get(const std::string& n) const;
  std::string get_str(const std::string& n) const;
  bool has(const std::string& n) const { return given.count(n) > 0; }
};

// Parses argv[first..] accepting only the named flags; throws UsageError on any bad input.
Args parse_args(const std::vector<std::string>& accepted, int argc, const char* const* argv,
                int first);

// Converts one flag's text to a number and checks it against the flag's range.
double parse_number(const Flag& f, const std::string& text);

// "(0, 180]" etc.
std::string range_text(const Flag& f);

// The help text for one subcommand's flags.
std::string flags_help(const std::vector<std::string>& accepted);

}  // namespace abrods::theory
