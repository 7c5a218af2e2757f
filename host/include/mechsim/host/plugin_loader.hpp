#pragma once
// Plugin loading for hosts: one plugin file (Plugin::load) and a registry that discovers every
// plugin along a search path (PluginRegistry).
//
// Loading reads the descriptor's abiMajor/abiMinor before anything else and refuses a plugin whose
// ABI major differs from this host's. Components and mechanisms are handed out as shared_ptr whose
// deleter keeps the library loaded, so no object outlives its code.
#include <filesystem>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "mechsim/component.hpp"
#include "mechsim/mechanism.hpp"
#include "mechsim/plugin.hpp"

namespace mechsim::host {

// A plugin file that cannot be used: missing, not a shared library, no "mechsim_plugin" entry point,
// a different ABI major, or an invalid descriptor. The message names the file and the reason.
class PluginLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class LoadedLibrary;  // the boost::dll::shared_library, kept out of this header

// One loaded plugin library. Immutable after load; safe to share between threads.
class Plugin {
 public:
  // Loads `file` and validates its descriptor; throws PluginLoadError.
  static std::shared_ptr<const Plugin> load(const std::filesystem::path& file);

  const std::filesystem::path& file() const noexcept { return file_; }
  const PluginDescriptor& descriptor() const noexcept { return *descriptor_; }
  std::string name() const { return descriptor_->name; }
  std::string version() const { return descriptor_->version; }
  std::uint32_t abiMajor() const noexcept { return descriptor_->abiMajor; }
  std::uint32_t abiMinor() const noexcept { return descriptor_->abiMinor; }
  // The kind named `kind`, or nullptr.
  const ComponentKind* findKind(const std::string& kind) const noexcept;
  bool hasMechanism() const noexcept { return descriptor_->createMechanism != nullptr; }

  // A new instance of `kind`; throws PluginLoadError if the kind is unknown or its factory fails.
  std::shared_ptr<Component> createComponent(const std::string& kind) const;
  // The plugin's mechanism; throws PluginLoadError if it has none or the factory fails.
  std::shared_ptr<Mechanism> createMechanism() const;

 private:
  Plugin(std::shared_ptr<LoadedLibrary> library, const PluginDescriptor* descriptor,
         std::filesystem::path file);

  std::shared_ptr<LoadedLibrary> library_;
  const PluginDescriptor* descriptor_;
  std::filesystem::path file_;
};

// A plugin file (or folder) that was skipped, and why. Loading continues past it.
struct LoadFailure {
  std::filesystem::path file;
  std::string reason;  // full message, naming the file
};

// Every plugin found along a search path. Kind names are unique across plugins: the first plugin
// (in search-path order) that offers a kind keeps it and a later duplicate is a LoadFailure.
class PluginRegistry {
 public:
  // The search path a host uses, highest priority first: `extra` (e.g. --plugin-path), then the
  // folders of MECHSIM_PLUGIN_PATH (colon separated), then the build's plugin folder.
  static std::vector<std::filesystem::path> defaultSearchPath(
      const std::vector<std::filesystem::path>& extra = {});

  // Whether each file is first loaded in a child process (plugin_probe.hpp) so that a file that
  // crashes or hangs at load is a LoadFailure instead of the end of this process. `unprobed` is for
  // a process whose crash harms only itself and whose parent probed the same files: a sweep's case
  // process (the parent records a crash as the case's failure), where the probes doubled the cost
  // of loading the plugins, most of a short case's time.
  enum class Probe { inChild, unprobed };

  PluginRegistry() = default;
  // Discovers every plugin along `searchPath` (folders, or single plugin files).
  explicit PluginRegistry(const std::vector<std::filesystem::path>& searchPath, Probe probe = Probe::inChild);

  // Loads every file with the platform's shared-library suffix in `folder` (sorted by name), or
  // `folder` itself if it is a file. Failures are recorded, never thrown.
  void addPath(const std::filesystem::path& folderOrFile);
  // Loads one plugin file; returns false and records a failure if it cannot be used.
  bool addFile(const std::filesystem::path& file);

  const std::vector<std::shared_ptr<const Plugin>>& plugins() const noexcept { return plugins_; }
  const std::vector<LoadFailure>& failures() const noexcept { return failures_; }
  // One message per search-path folder or plugin file (or folder of a plugin file named on the path)
  // that users other than its owner can write: they could make the host run their code. The plugin
  // is still loaded.
  const std::vector<std::string>& warnings() const noexcept { return warnings_; }

  // The plugin offering `kind`, or nullptr.
  const Plugin* pluginForKind(const std::string& kind) const noexcept;
  // The plugin named `name`, or nullptr.
  const Plugin* findPlugin(const std::string& name) const noexcept;
  // All kinds, in load order (for "unknown kind" messages and `mechsim list`).
  std::vector<std::string> kindNames() const;

  // The plugin offering `kind`; throws PluginLoadError naming the known kinds if `kind` is unknown.
  const Plugin& pluginFor(const std::string& kind) const;
  // A new component of `kind`; throws PluginLoadError as pluginFor does.
  std::shared_ptr<Component> createComponent(const std::string& kind) const;
  // The mechanism of plugin `pluginName`; throws PluginLoadError if unknown or without mechanism.
  std::shared_ptr<Mechanism> createMechanism(const std::string& pluginName) const;

 private:
  Probe probe_ = Probe::inChild;
  std::vector<std::shared_ptr<const Plugin>> plugins_;
  std::vector<LoadFailure> failures_;
  std::vector<std::string> warnings_;
  std::set<std::filesystem::path> permissionsChecked_;  // each path is warned about once

  void checkPermissions(const std::filesystem::path& path, const char* what);
};

}  // namespace mechsim::host
