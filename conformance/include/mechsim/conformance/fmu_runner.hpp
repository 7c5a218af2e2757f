#pragma once
// The conformance kit for FMUs (library mechsim::conformance_fmu): an FMI 3.0 or 2.0 Co-Simulation
// FMU checked against the standard (archive, modelDescription.xml, binary) and, imported as a
// Component by the host's own importer (fmi/import), against the component contract.
#include <string>
#include <vector>

#include "mechsim/conformance/cli.hpp"
#include "mechsim/conformance/runner.hpp"

namespace mechsim::conformance {

// Every check in order; a check whose prerequisite did not pass is skipped. The subject of every
// result is "fmu". options.components, kinds and mechanism do not apply.
Report runFmu(const std::string& fmuFile, const RunOptions& options = {}, const ResultSink& sink = {});

// The names of the FMU checks, in the order they run.
std::vector<std::string> fmuCheckNames();

// runFmu and fmuCheckNames for runCli.
FmuRunner fmuRunner();

}  // namespace mechsim::conformance
