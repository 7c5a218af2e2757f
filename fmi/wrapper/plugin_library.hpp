#pragma once
// The component plugin an FMU carries in resources/mechsim/: its bundled dependencies are loaded
// first, by absolute path, so that the plugin's own DT_NEEDED entries resolve (by soname) to the
// copies inside the FMU and nothing is looked up on the machine's library path.
#include <memory>
#include <string>
#include <vector>

#include "mechsim/fmi/manifest.hpp"
#include "mechsim/plugin.hpp"

namespace mechsim::fmi {

class PluginLibrary {
 public:
  // folder: resources/mechsim/ (absolute). Throws std::runtime_error naming the file and the reason.
  PluginLibrary(const std::string& folder, const FmuManifest& manifest);
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  const PluginDescriptor& descriptor() const noexcept { return *descriptor_; }
  // A new instance of the manifest's kind; throws if the factory returns none.
  std::unique_ptr<Component> create() const;

 private:
  std::vector<void*> handles_;  // dependencies, then the plugin; closed in reverse order
  const PluginDescriptor* descriptor_ = nullptr;
  const ComponentKind* kind_ = nullptr;
};

}  // namespace mechsim::fmi
