// The rus6 plugin's descriptor: three component kinds and the mechanism.
#include "mechsim/rus6_plugin/components.hpp"
#include "mechsim/sdk/export.hpp"

namespace {

template <std::unique_ptr<mechsim::Component> (*make)()>
mechsim::Component* create() noexcept {
  try {
    return make().release();
  } catch (...) {
    return nullptr;
  }
}

mechsim::Mechanism* createMechanism() noexcept {
  try {
    return mechsim::rus6_plugin::makeMechanism().release();
  } catch (...) {
    return nullptr;
  }
}

const mechsim::ComponentKind kKinds[] = {
    {"rus6.ik", "6-RUS inverse kinematics: platform pose/velocity/acceleration -> all 36 joints",
     &create<mechsim::rus6_plugin::makeIkComponent>},
    {"rus6.inverse_dynamics", "6-RUS inverse dynamics: platform motion + tool loads -> 6 actuator torques",
     &create<mechsim::rus6_plugin::makeInverseDynamicsComponent>},
    {"rus6.plant", "6-RUS forward dynamics (GGL DAE, SUNDIALS IDA): torques -> platform and joint motion",
     &create<mechsim::rus6_plugin::makePlantComponent>},
};

const mechsim::PluginDescriptor kDescriptor = {mechsim::kAbiMajor, mechsim::kAbiMinor, "rus6", "2.0.0", kKinds,
                                               static_cast<std::uint32_t>(sizeof(kKinds) / sizeof(kKinds[0])),
                                               &createMechanism};

}  // namespace

namespace mechsim::rus6_plugin {
const PluginDescriptor* descriptor() noexcept { return &kDescriptor; }
}  // namespace mechsim::rus6_plugin

MECHSIM_EXPORT_PLUGIN(mechsim::rus6_plugin::descriptor)
