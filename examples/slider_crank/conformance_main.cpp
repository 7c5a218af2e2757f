// Runs the mechsim conformance kit on a plugin file: the same as `mechsim conformance PLUGIN`.
#include <iostream>
#include <string>
#include <vector>

#include "mechsim/conformance/cli.hpp"

int main(int argc, char** argv) {
  return mechsim::conformance::runCli(std::vector<std::string>(argv + 1, argv + argc), std::cout);
}
