#pragma once
// The `mechsim conformance` command: args are the arguments after "conformance".
//
//   conformance PLUGIN|FILE.fmu [--kind KIND]... [--no-mechanism] [--junit FILE] [--no-fork] [--timeout S]
//
// PLUGIN is a plugin file or the name of a plugin on the host's search path; a file ending in .fmu is
// checked by `fmu` (mechsim/conformance/fmu_runner.hpp), if given. Prints one line per check (with
// the reason for any failure) and a summary; returns 0 if every check passed or was skipped, 1 if any
// failed, 2 for a usage error or a plugin that cannot be found.
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "mechsim/conformance/runner.hpp"

namespace mechsim::conformance {

// The FMU checks (fmuRunner() of mechsim/conformance/fmu_runner.hpp), which the plugin-only library
// does not link: `run` checks an FMU file, `checks` names its checks in order.
struct FmuRunner {
  std::function<Report(const std::string& fmu, const RunOptions& options, const ResultSink& sink)> run;
  std::vector<std::string> checks;
};

int runCli(const std::vector<std::string>& args, std::ostream& out, const FmuRunner& fmu = {});

}  // namespace mechsim::conformance
