// The rrrur3 plugin: the 3-RRRUR surgical parallel mechanism (docs/mechanisms/rrrur3.md).
#include "mechsim/plugin.hpp"
#include "mechsim/rrrur3_plugin/ik_component.hpp"
#include "mechsim/rrrur3_plugin/inverse_dynamics_component.hpp"
#include "mechsim/rrrur3_plugin/plant_component.hpp"
#include "mechsim/rrrur3_plugin/rrrur3_mechanism.hpp"
#include "mechsim/sdk/export.hpp"
#include "mechsim/sdk/factory.hpp"

namespace mechsim::rrrur3_plugin {

namespace {

const ComponentKind kKinds[] = {
    sdk::componentKind<IkComponent>(),
    sdk::componentKind<InverseDynamicsComponent>(),
    sdk::componentKind<PlantComponent>(),
};

}  // namespace

const PluginDescriptor* rrrur3Plugin() noexcept {
  static const PluginDescriptor descriptor{kAbiMajor, kAbiMinor, "rrrur3", "2.0.0", kKinds,
                                           static_cast<std::uint32_t>(sizeof(kKinds) / sizeof(kKinds[0])),
                                           &sdk::createMechanism<Rrrur3Mechanism>};
  return &descriptor;
}

}  // namespace mechsim::rrrur3_plugin

MECHSIM_EXPORT_PLUGIN(mechsim::rrrur3_plugin::rrrur3Plugin)
