// The rus6 plugin: the 6-RUS parallel robot of the RUS thesis (docs/mechanisms/rus6.md), three
// component kinds and the mechanism.
#include "mechsim/plugin.hpp"
#include "mechsim/rus6_plugin/ik_component.hpp"
#include "mechsim/rus6_plugin/inverse_dynamics_component.hpp"
#include "mechsim/rus6_plugin/plant_component.hpp"
#include "mechsim/rus6_plugin/rus6_mechanism.hpp"
#include "mechsim/sdk/export.hpp"
#include "mechsim/sdk/factory.hpp"

namespace mechsim::rus6_plugin {

namespace {

const ComponentKind kKinds[] = {
    sdk::componentKind<IkComponent>(),
    sdk::componentKind<InverseDynamicsComponent>(),
    sdk::componentKind<PlantComponent>(),
};

}  // namespace

const PluginDescriptor* rus6Plugin() noexcept {
  static const PluginDescriptor descriptor{kAbiMajor, kAbiMinor, "rus6", "2.0.0", kKinds,
                                           static_cast<std::uint32_t>(sizeof(kKinds) / sizeof(kKinds[0])),
                                           &sdk::createMechanism<Rus6Mechanism>};
  return &descriptor;
}

}  // namespace mechsim::rus6_plugin

MECHSIM_EXPORT_PLUGIN(mechsim::rus6_plugin::rus6Plugin)
