#pragma once
// rus6.inverse_dynamics: platform pose, Z-Y-Z rates and accelerations and the tool loads in; the six
// actuator torques out (direct feedthrough), every joint reaction as local variables (rus6.md §6).
// `formulation` chooses the production path (§6.3) or the thesis's 78x78 Newton-Euler system (§6.2).
#include <cstdint>
#include <memory>

#include "mechsim/rus6/inverse_dynamics.hpp"
#include "mechsim/rus6/thesis_dynamics.hpp"
#include "mechsim/rus6_plugin/rus6_component.hpp"

namespace mechsim::rus6_plugin {

class InverseDynamicsComponent final : public Rus6Component {
 public:
  static constexpr const char* kKind = "rus6.inverse_dynamics";
  static constexpr const char* kDescription =
      "6-RUS inverse dynamics: platform motion + tool loads -> 6 actuator torques";
  InverseDynamicsComponent();

 private:
  void onEnterInitialization(double tolerance, double startTime, double stopTime) override;
  void evaluateOutputs() override;
  void step(double, double) override {}

  std::int64_t formulation_ = 0, uAxis_ = 0;
  rus6::Vector6d task_[3];  // pose, rates, accelerations; start: at rest at the thesis start pose
  rus6::ToolLoad load_;
  rus6::DynamicsResult result_;
  rus6::IkSolution ik_;
  std::unique_ptr<rus6::ThesisDynamics> thesis_;
};

}  // namespace mechsim::rus6_plugin
