// thetac-predict: the continuum theory of trapping on the command line (see --help).
#include <cstring>
#include <iostream>
#include <sstream>

#include "commands.h"

using namespace abrods::theory;

int main(int argc, char** argv) {
  int first = 1;
  const Command* cmd = &commands().front();
  if (argc > 1 && argv[1][0] != '-') {
    cmd = nullptr;
    for (const auto& c : commands())
      if (c.name == argv[1]) cmd = &c;
    if (!cmd) {
      std::cerr << "thetac-predict: unknown subcommand '" << argv[1]
                << "'; valid: predict ode trap supply energy fit (see --help)\n";
      return 2;
    }
    first = 2;
  }
  try {
    const Args args = parse_args(cmd->flags, argc, argv, first);
    if (args.help) {
      std::cout << help_text();
      return 0;
    }
    const std::string fm = args.get_str("format");
    const Format format = fm == "csv" ? Format::kCsv : fm == "json" ? Format::kJson : Format::kText;
    // Render into a buffer first so a failure never leaves half a table on stdout.
    std::ostringstream out;
    render(cmd->run(args), format, out);
    std::cout << out.str();
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "thetac-predict " << cmd->name << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "thetac-predict " << cmd->name << ": error: " << e.what() << "\n";
    return 1;
  }
}
