#pragma once
// The Plugin contract: what a mechsim plugin library exports.
//
// Each library exports one symbol, `mechsim_plugin`, a function returning a pointer to a static
// PluginDescriptor (use MECHSIM_EXPORT_PLUGIN from the SDK, mechsim/sdk/export.hpp). Its first two
// fields are plain integers at a fixed offset so that a host can read the ABI version of any
// plugin, old or new, before trusting the rest.
#include <cstdint>

#include "mechsim/component.hpp"
#include "mechsim/mechanism.hpp"

namespace mechsim {

// Bump the major version on any change of layout or virtual functions in interfaces/.
inline constexpr std::uint32_t kAbiMajor = 3;  // 2: typed variables; 3: Mechanism::visuals, bodyPoses
inline constexpr std::uint32_t kAbiMinor = 0;

struct ComponentKind {
  const char* name;         // e.g. "rus6.plant"
  const char* description;  // one line
  // Returns a new instance, or nullptr (never throws). The host deletes it through the virtual
  // destructor while it still holds the library.
  Component* (*create)() noexcept;
};

struct PluginDescriptor {
  std::uint32_t abiMajor;  // must stay first
  std::uint32_t abiMinor;  // must stay second
  const char* name;        // e.g. "rus6"
  const char* version;     // semantic version of the plugin, e.g. "1.0.0"
  const ComponentKind* kinds;
  std::uint32_t kindCount;
  // The library's mechanism (nullptr for plugins without one, such as blocks).
  Mechanism* (*createMechanism)() noexcept;
};

using PluginEntry = const PluginDescriptor* ();

}  // namespace mechsim

