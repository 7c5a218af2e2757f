#pragma once
// humanoid.inverse_dynamics: humanoid.md §10 as a component. Inputs: the pelvis frame, the 22 joints with
// rates and accelerations, the stance flags. Outputs (feedthrough): the 22 joint torques of the
// selected mode (id.mode) and method (id.method: NOC or RNEA), the base residual, and — always from
// physical mode, so that thesis-mode runs report where their ZMP goes — the ground wrench of each
// foot about its sole point S, the ZMP (centre of pressure of the stance foot) and the weld flags.
// Without a normal force there is no ZMP: zmp.defined = 0 and zmp.* is a finite stand-in (never NaN).
#include <cstdint>
#include <memory>

#include "mechsim/humanoid/inverse_dynamics.hpp"
#include "mechsim/humanoid/stance_weld.hpp"
#include "mechsim/humanoid_plugin/humanoid_component.hpp"
#include "mechsim/humanoid_plugin/joint_variables.hpp"

namespace mechsim::humanoid_plugin {

class InverseDynamicsComponent final : public HumanoidComponent {
 public:
  static constexpr const char* kKind = "humanoid.inverse_dynamics";
  static constexpr const char* kDescription =
      "humanoid inverse dynamics (humanoid.md §10): joint states -> 22 joint torques, ground wrench, ZMP, weld flags";
  InverseDynamicsComponent();

 private:
  void onEnterInitialization(double tolerance, double startTime, double stopTime) override;
  void evaluateOutputs() override;
  void step(double, double) override {}  // stateless

  std::int64_t method_ = 0, baseAcceleration_ = 0;  // Enumerations
  FrameVariables pelvis_;
  JointVariables joints_;
  bool stance_[2] = {true, false};
  std::array<double, humanoid::kJoints> tau_{};
  std::array<double, 6> baseResidual_{};
  std::array<double, 12> wrench_{};  // per foot: n_S (3), f (3)
  ContactMonitors monitors_;
  bool zmpDefined_ = true;

  std::unique_ptr<humanoid::HumanoidModel> model_, physicalModel_;
  std::unique_ptr<humanoid::HumanoidInverseDynamics> id_, physicalId_;  // physicalId_: thesis mode only
  std::unique_ptr<humanoid::StanceWeld> weld_;
  Eigen::VectorXd q_, v_, a_;
  humanoid::InverseDynamicsResult result_, physical_;
};

}  // namespace mechsim::humanoid_plugin
