// The rus6 plugin: the 6-RUS parallel robot of the RUS thesis (docs/mechanisms/rus6.md), three
// component kinds and the mechanism.
#include "mechsim/plugin.hpp"
#include "mechsim/rus6_plugin/components.hpp"
#include "mechsim/sdk/export.hpp"
#include "mechsim/sdk/factory.hpp"

namespace mechsim::rus6_plugin {

namespace {

const ComponentKind kKinds[] = {
    {"rus6.ik", "6-RUS inverse kinematics: platform pose/velocity/acceleration -> all 36 joints",
     &sdk::createComponentWith<makeIkComponent>},
    {"rus6.inverse_dynamics", "6-RUS inverse dynamics: platform motion + tool loads -> 6 actuator torques",
     &sdk::createComponentWith<makeInverseDynamicsComponent>},
    {"rus6.plant", "6-RUS forward dynamics (GGL DAE, SUNDIALS IDA): torques -> platform and joint motion",
     &sdk::createComponentWith<makePlantComponent>},
};

}  // namespace

const PluginDescriptor* rus6Plugin() noexcept {
  static const PluginDescriptor descriptor{kAbiMajor, kAbiMinor, "rus6", "2.0.0", kKinds,
                                           static_cast<std::uint32_t>(sizeof(kKinds) / sizeof(kKinds[0])),
                                           &sdk::createMechanismWith<makeMechanism>};
  return &descriptor;
}

}  // namespace mechsim::rus6_plugin

MECHSIM_EXPORT_PLUGIN(mechsim::rus6_plugin::rus6Plugin)
