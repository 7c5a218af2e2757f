// mechsim-conformance: the kit as a program of its own (the same as `mechsim conformance`).
#include <iostream>

#include "mechsim/conformance/cli.hpp"

int main(int argc, char** argv) {
  return mechsim::conformance::runCli(std::vector<std::string>(argv + 1, argv + argc), std::cout);
}
