// The blocks plugin: trajectory, controller and tracking-error components that wire mechanisms into scenarios.
#include "mechsim/blocks/pd_controller.hpp"
#include "mechsim/blocks/pose_error.hpp"
#include "mechsim/blocks/quintic_trajectory.hpp"
#include "mechsim/plugin.hpp"
#include "mechsim/sdk/export.hpp"
#include "mechsim/sdk/factory.hpp"

namespace mechsim::blocks {

namespace {

// A PD controller whose width is fixed by its kind, default-constructible for the SDK factory.
template <int Width>
struct PdOfWidth final : PdController {
  PdOfWidth() : PdController(Width) {}
};

template <int Width>
Component* createPd() noexcept {
  return sdk::createComponent<PdOfWidth<Width>>();
}

constexpr const char* kPdDescription = "vector PD law with feedforward (width in the kind name)";

const ComponentKind kKinds[] = {
    sdk::componentKind<QuinticTrajectory>(),
    {"controller.pd1", kPdDescription, &createPd<1>},   {"controller.pd2", kPdDescription, &createPd<2>},
    {"controller.pd3", kPdDescription, &createPd<3>},   {"controller.pd6", kPdDescription, &createPd<6>},
    {"controller.pd12", kPdDescription, &createPd<12>}, {"controller.pd18", kPdDescription, &createPd<18>},
    {"controller.pd22", kPdDescription, &createPd<22>}, {"controller.pd28", kPdDescription, &createPd<28>},
    {"controller.pd36", kPdDescription, &createPd<36>},
    sdk::componentKind<PoseError>(),
};
static_assert(sizeof(kKinds) / sizeof(kKinds[0]) == 2 + kPdWidths.size(), "one PD kind per entry of kPdWidths");

}  // namespace

const PluginDescriptor* blocksPlugin() noexcept {
  static const PluginDescriptor descriptor{kAbiMajor, kAbiMinor, "blocks", "1.0.0", kKinds,
                                           static_cast<std::uint32_t>(sizeof(kKinds) / sizeof(kKinds[0])), nullptr};
  return &descriptor;
}

}  // namespace mechsim::blocks

MECHSIM_EXPORT_PLUGIN(mechsim::blocks::blocksPlugin)
