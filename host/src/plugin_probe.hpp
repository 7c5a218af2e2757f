#pragma once
// A plugin file is loaded in a child process first (fork, then the whole of Plugin::load there:
// dlopen with the library's static initialisers, the entry point, the descriptor checks), so that a
// file that crashes, aborts or hangs while loading takes down only the child. The host loads it
// itself only after the child managed to.
#include <chrono>
#include <filesystem>
#include <string>

namespace mechsim::host {

// "" if `file` loads in a child process, else why not, naming the file: the child's PluginLoadError
// message, the signal it died of, or that it did not finish within `timeout` (it is then killed).
std::string probePluginInChild(const std::filesystem::path& file, std::chrono::milliseconds timeout);

}  // namespace mechsim::host
