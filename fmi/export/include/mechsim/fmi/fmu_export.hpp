#pragma once
// `mechsim export-fmu`: one component kind as a self-contained Co-Simulation FMU (fmi/README.md).
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mechsim/host/plugin_loader.hpp"

namespace mechsim::fmi {

// Any reason the FMU cannot be written; the message names the option, variable or file.
class ExportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ExportOptions {
  std::string kind;
  std::filesystem::path output;
  int fmiVersion = 3;                        // 3 or 2
  std::optional<std::string> parameterSet;   // a named set of the kind's plugin
  std::vector<std::string> assignments;      // "name=value", SI units
  std::filesystem::path binaryFolder;        // holds libmechsim_fmu3.so and libmechsim_fmu2.so
};

struct ExportResult {
  std::string modelIdentifier;
  std::string instantiationToken;
  std::vector<std::string> bundledLibraries;  // file names under resources/mechsim/
};

// A valid C identifier from a kind: "rus6.plant" -> "rus6_plant".
std::string modelIdentifier(const std::string& kind);

ExportResult exportFmu(const host::PluginRegistry& plugins, const ExportOptions& options);

}  // namespace mechsim::fmi
