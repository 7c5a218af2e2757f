#include "plugin_options.hpp"

#include <iostream>

namespace mechsim::cli {

std::vector<std::filesystem::path> searchPath(Arguments& args) {
  std::vector<std::filesystem::path> extra;
  for (const auto& p : args.options("--plugin-path")) extra.emplace_back(p);
  return host::PluginRegistry::defaultSearchPath(extra);
}

host::PluginRegistry loadPlugins(const std::vector<std::filesystem::path>& path, bool warn,
                                 host::PluginRegistry::Probe probe) {
  host::PluginRegistry registry(path, probe);
  if (warn) {
    for (const auto& w : registry.warnings()) std::cerr << "mechsim: warning: " << w << "\n";
    for (const auto& f : registry.failures()) std::cerr << "mechsim: warning: " << f.reason << "\n";
  }
  return registry;
}

}  // namespace mechsim::cli
