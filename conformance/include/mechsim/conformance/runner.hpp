#pragma once
// Runs the whole kit over one plugin file: plugin.descriptor, then every component check for each
// selected kind and every mechanism check. A check whose prerequisite failed or was skipped is
// skipped with that reason, so each defect is reported by the check meant to catch it.
#include <functional>
#include <string>
#include <vector>

#include "mechsim/conformance/isolation.hpp"
#include "mechsim/conformance/result.hpp"

namespace mechsim::conformance {

struct RunOptions {
  bool components = true;          // run the component checks
  std::vector<std::string> kinds;  // component kinds to check; empty = all of the plugin's kinds
  bool mechanism = true;           // run the mechanism checks if the plugin has a mechanism
  IsolationOptions isolation;
};

// Called after each check, in order (for a live report).
using ResultSink = std::function<void(const CheckResult&)>;

Report runPlugin(const std::string& pluginFile, const RunOptions& options = {}, const ResultSink& sink = {});

// The names of every check, in the order they run (for --help and documentation).
std::vector<std::string> checkNames();

}  // namespace mechsim::conformance
