#pragma once
// Outputs never overwrite what a run reads. An output path that is the scenario file, an FMU the
// scenario imports or a loaded plugin is refused before anything is opened for writing. "Is" means
// the same file by device and inode, so another spelling, a hard link or a symbolic link is caught too.
#include <filesystem>
#include <string>
#include <vector>

#include "mechsim/host/plugin_loader.hpp"
#include "mechsim/host/scenario.hpp"

namespace mechsim::host {

struct InputFile {
  std::string role;  // for the message: "the scenario", "the FMU of component 'motor'", "plugin 'rus6'"
  std::filesystem::path path;
};

// What a run of `scenario` reads: the scenario file, the FMUs of its `kind: fmu` components and
// every plugin file in `plugins`.
std::vector<InputFile> inputFiles(const Scenario& scenario, const PluginRegistry& plugins);
// Every plugin file in `plugins` (for commands without a scenario, e.g. export-fmu).
std::vector<InputFile> inputFiles(const PluginRegistry& plugins);

// Throws HostError naming `option`, the output and the input it would overwrite. An output that
// does not exist yet is always accepted.
void refuseOutputOverInputs(const std::string& option, const std::filesystem::path& output,
                            const std::vector<InputFile>& inputs);

}  // namespace mechsim::host
