// `mechsim conformance` in a build without the conformance kit (MECHSIM_BUILD_TESTS=OFF).
#include <iostream>

#include "commands.hpp"

namespace mechsim::cli {

int conformanceCommand(const std::vector<std::string>& args) {
  const bool help = !args.empty() && (args[0] == "--help" || args[0] == "-h");
  (help ? std::cout : std::cerr)
      << "usage: mechsim conformance PLUGIN [--kind KIND] [--junit FILE]\n"
      << "\nChecks a plugin against the mechsim contracts.\n"
      << "\nThe conformance kit is not built into this mechsim: configure with -DMECHSIM_BUILD_TESTS=ON (it\n"
      << "lives in tests/conformance/kit) and rebuild the `mechsim` target.\n";
  return help ? 0 : 1;
}

}  // namespace mechsim::cli
