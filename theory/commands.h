// The subcommands of thetac-predict, each turning parsed flags into a Report.
#pragma once

#include <string>
#include <vector>

#include "cli.h"
#include "report.h"

namespace abrods::theory {

struct Command {
  std::string name;
  std::string usage;    // one line
  std::string summary;  // one line
  std::vector<std::string> flags;
  Report (*run)(const Args&);
};

const std::vector<Command>& commands();

// Full help: every subcommand with every flag, its unit, range and default.
std::string help_text();

}  // namespace abrods::theory
