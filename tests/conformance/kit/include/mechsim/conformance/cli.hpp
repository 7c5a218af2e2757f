#pragma once
// The `mechsim conformance` command: args are the arguments after "conformance".
//
//   conformance PLUGIN [--kind KIND]... [--no-mechanism] [--junit FILE] [--no-fork] [--timeout S]
//
// PLUGIN is a plugin file or the name of a plugin on the host's search path. Prints one line per
// check (with the reason for any failure) and a summary; returns 0 if every check passed or was
// skipped, 1 if any failed, 2 for a usage error or a plugin that cannot be found.
#include <ostream>
#include <string>
#include <vector>

namespace mechsim::conformance {

int runCli(const std::vector<std::string>& args, std::ostream& out);

}  // namespace mechsim::conformance
