#pragma once
// What an FMU must carry to run where mechsim is not installed: the plugin file and every shared
// library it needs beyond the C and C++ runtime (glibc, libm, libstdc++, libgcc_s), found through the
// dynamic linker's own resolution of the loaded plugin (so exactly the files the host uses).
#include <filesystem>
#include <vector>

namespace mechsim::fmi {

struct PluginBundle {
  std::filesystem::path plugin;
  std::vector<std::filesystem::path> libraries;  // load order: every library after its dependencies
};

// Throws std::runtime_error naming the file that cannot be loaded or resolved.
PluginBundle collectBundle(const std::filesystem::path& pluginFile);

// True for the runtime libraries every Linux machine with a C++ runtime has (not bundled).
bool isSystemRuntime(const std::string& soname);

}  // namespace mechsim::fmi
