#pragma once
// humanoid.ik: closed-form whole-body IK (humanoid.md §8) as a component. Inputs: the pelvis frame (point
// c), both foot frames (toes orientation and the ik.foot_point: ankle centre A by default) and the
// 8 upper-body joints `<joint>.in` (+ .dot, .ddot), passed through. Outputs (feedthrough): the 22
// joints with rates and accelerations, and the named leg points H, K, A, S, p.
#include <memory>

#include "mechsim/humanoid/leg_ik.hpp"
#include "mechsim/humanoid_plugin/humanoid_component.hpp"
#include "mechsim/humanoid_plugin/joint_variables.hpp"

namespace mechsim::humanoid_plugin {

class IkComponent final : public HumanoidComponent {
 public:
  static constexpr const char* kKind = "humanoid.ik";
  static constexpr const char* kDescription =
      "humanoid closed-form leg IK (humanoid.md §8): pelvis and foot frames -> 22 joint angles, rates, accelerations";
  IkComponent();

 private:
  void onEnterInitialization(double tolerance, double startTime, double stopTime) override;
  void evaluateOutputs() override;
  void step(double, double) override {}  // stateless

  FrameVariables pelvis_, foot_[2];
  std::array<double, 8> upperQ_{}, upperV_{}, upperA_{};
  JointVariables joints_;
  std::array<double, 30> points_{};  // per leg: H, K, A, S, p (x, y, z)
  std::unique_ptr<humanoid::HumanoidModel> model_;
  std::unique_ptr<humanoid::LegIk> ik_;
  std::unique_ptr<core::TreeData> data_;
  Eigen::VectorXd q_, v_, a_;
};

}  // namespace mechsim::humanoid_plugin
