// The humanoid plugin: the 28-DOF biped of the humanoid thesis (docs/mechanisms/humanoid.md)
// as components and as a Mechanism.
#include "mechsim/humanoid_plugin/gait_component.hpp"
#include "mechsim/humanoid_plugin/humanoid_mechanism.hpp"
#include "mechsim/humanoid_plugin/ik_component.hpp"
#include "mechsim/humanoid_plugin/inverse_dynamics_component.hpp"
#include "mechsim/humanoid_plugin/plant_component.hpp"
#include "mechsim/plugin.hpp"
#include "mechsim/sdk/export.hpp"
#include "mechsim/sdk/factory.hpp"

namespace mechsim::humanoid_plugin {

namespace {

const ComponentKind kKinds[] = {
    sdk::componentKind<GaitComponent>(),
    sdk::componentKind<IkComponent>(),
    sdk::componentKind<InverseDynamicsComponent>(),
    sdk::componentKind<PlantComponent>(),
};

}  // namespace

const PluginDescriptor* humanoidPlugin() noexcept {
  static const PluginDescriptor descriptor{kAbiMajor, kAbiMinor, "humanoid", "2.0.0", kKinds,
                                           static_cast<std::uint32_t>(sizeof(kKinds) / sizeof(kKinds[0])),
                                           &sdk::createMechanism<HumanoidMechanism>};
  return &descriptor;
}

}  // namespace mechsim::humanoid_plugin

MECHSIM_EXPORT_PLUGIN(mechsim::humanoid_plugin::humanoidPlugin)
