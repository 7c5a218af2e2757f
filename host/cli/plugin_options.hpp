#pragma once
// The plugin search path of a command (--plugin-path folders first, then the default search path)
// and the registry loaded from it.
#include <filesystem>
#include <vector>

#include "arguments.hpp"
#include "mechsim/host/plugin_loader.hpp"

namespace mechsim::cli {

std::vector<std::filesystem::path> searchPath(Arguments& args);
// With `warn`, every load failure is printed to stderr as a warning; the command goes on.
host::PluginRegistry loadPlugins(const std::vector<std::filesystem::path>& path, bool warn = true,
                                 host::PluginRegistry::Probe probe = host::PluginRegistry::Probe::inChild);

}  // namespace mechsim::cli
