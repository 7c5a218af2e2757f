// The humanoid plugin: the 28-DOF biped of the humanoid thesis (spec docs/mechanisms/humanoid.md)
// as components and as a Mechanism.
#include "mechsim/humanoid_plugin/gait_component.hpp"
#include "mechsim/humanoid_plugin/humanoid_mechanism.hpp"
#include "mechsim/humanoid_plugin/ik_component.hpp"
#include "mechsim/humanoid_plugin/inverse_dynamics_component.hpp"
#include "mechsim/humanoid_plugin/plant_component.hpp"
#include "mechsim/plugin.hpp"
#include "mechsim/sdk/export.hpp"

namespace mechsim::humanoid_plugin {

namespace {

// Construction allocates the variable table; a failure becomes nullptr, as the contract asks.
template <class T>
Component* create() noexcept {
  try {
    return new T();
  } catch (...) {
    return nullptr;
  }
}

Mechanism* createMechanism() noexcept {
  try {
    return new HumanoidMechanism();
  } catch (...) {
    return nullptr;
  }
}

const ComponentKind kKinds[] = {
    {GaitComponent::kKind, GaitComponent::kDescription, &create<GaitComponent>},
    {IkComponent::kKind, IkComponent::kDescription, &create<IkComponent>},
    {InverseDynamicsComponent::kKind, InverseDynamicsComponent::kDescription, &create<InverseDynamicsComponent>},
    {PlantComponent::kKind, PlantComponent::kDescription, &create<PlantComponent>},
};

}  // namespace

const PluginDescriptor* humanoidPlugin() noexcept {
  static const PluginDescriptor descriptor{kAbiMajor, kAbiMinor, "humanoid", "1.0.0", kKinds,
                                           static_cast<std::uint32_t>(sizeof(kKinds) / sizeof(kKinds[0])),
                                           &createMechanism};
  return &descriptor;
}

}  // namespace mechsim::humanoid_plugin

MECHSIM_EXPORT_PLUGIN(mechsim::humanoid_plugin::humanoidPlugin)
