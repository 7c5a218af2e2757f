// mechsim-conformance: the kit as a program of its own (the same as `mechsim conformance`).
#include <iostream>

#include "mechsim/conformance/cli.hpp"
#include "mechsim/conformance/fmu_runner.hpp"

int main(int argc, char** argv) {
  using namespace mechsim::conformance;
  return runCli(std::vector<std::string>(argv + 1, argv + argc), std::cout, fmuRunner());
}
