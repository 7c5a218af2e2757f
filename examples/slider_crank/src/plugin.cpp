#include "plugin.hpp"

#include "components.hpp"
#include "mechanism.hpp"

namespace slider_crank {

namespace {

mechsim::Mechanism* createMechanism() noexcept {
  try {
    return new SliderCrankMechanism();
  } catch (...) {
    return nullptr;
  }
}

const mechsim::ComponentKind kKinds[] = {
    {"slider_crank.plant", "forward dynamics (GGL DAE integrated by IDA)", &createPlant},
    {"slider_crank.ik", "inverse kinematics: slider target to joint q, v, a", &createIk},
    {"slider_crank.inverse_dynamics", "inverse dynamics: joint q, v, a to crank torque", &createInverseDynamics},
};

}  // namespace

const mechsim::PluginDescriptor* descriptor() noexcept {
  static const mechsim::PluginDescriptor d{mechsim::kAbiMajor, mechsim::kAbiMinor, "slider_crank", "1.0.0",
                                           kKinds, 3, &createMechanism};
  return &d;
}

}  // namespace slider_crank
