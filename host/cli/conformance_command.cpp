// `mechsim conformance`, forwarded to the conformance kit (built with the tests).
#include <iostream>

#include "commands.hpp"
#include "mechsim/conformance/cli.hpp"
#include "mechsim/conformance/fmu_runner.hpp"

namespace mechsim::cli {

int conformanceCommand(const std::vector<std::string>& args) {
  return conformance::runCli(args, std::cout, conformance::fmuRunner());
}

}  // namespace mechsim::cli
