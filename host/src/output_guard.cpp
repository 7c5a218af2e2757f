#include "mechsim/host/output_guard.hpp"

#include <sys/stat.h>

#include "mechsim/host/error.hpp"

namespace mechsim::host {

namespace {

bool sameFile(const struct stat& a, const std::filesystem::path& b) {
  struct stat s {};
  return ::stat(b.c_str(), &s) == 0 && s.st_dev == a.st_dev && s.st_ino == a.st_ino;
}

}  // namespace

std::vector<InputFile> inputFiles(const PluginRegistry& plugins) {
  std::vector<InputFile> files;
  for (const auto& plugin : plugins.plugins())
    files.push_back({"plugin '" + plugin->name() + "'", plugin->file()});
  return files;
}

std::vector<InputFile> inputFiles(const Scenario& scenario, const PluginRegistry& plugins) {
  std::vector<InputFile> files = {{"the scenario", scenario.file}};
  for (const ComponentSpec& c : scenario.components)
    if (c.kind == kFmuKind) files.push_back({"the FMU of component '" + c.name + "'", fmuFile(scenario, c)});
  for (InputFile& f : inputFiles(plugins)) files.push_back(std::move(f));
  return files;
}

void refuseOutputOverInputs(const std::string& option, const std::filesystem::path& output,
                            const std::vector<InputFile>& inputs) {
  struct stat out {};
  if (::stat(output.c_str(), &out) != 0) return;  // nothing there yet
  for (const InputFile& in : inputs)
    if (sameFile(out, in.path))
      throw HostError(option + " '" + output.string() + "' is " + in.role + " ('" + in.path.string() +
                      "', the same file): writing it would destroy it; choose another output");
}

}  // namespace mechsim::host
