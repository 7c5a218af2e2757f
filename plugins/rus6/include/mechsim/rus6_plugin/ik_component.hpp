#pragma once
// rus6.ik: platform pose, Z-Y-Z rates and accelerations in; all 36 joint positions, rates and
// accelerations out (closed-form IK, rus6.md §5). Stateless: every output is direct feedthrough.
#include "mechsim/rus6_plugin/rus6_component.hpp"

namespace mechsim::rus6_plugin {

class IkComponent final : public Rus6Component {
 public:
  static constexpr const char* kKind = "rus6.ik";
  static constexpr const char* kDescription =
      "6-RUS inverse kinematics: platform pose/velocity/acceleration -> all 36 joints";
  IkComponent();

 private:
  void evaluateOutputs() override;
  void step(double, double) override {}

  rus6::Vector6d task_[3];  // pose, rates, accelerations; start: at rest at the thesis start pose
  using Joints = Eigen::Matrix<double, rus6::kJointCoordinates, 1>;
  Joints joints_[3] = {Joints::Zero(), Joints::Zero(), Joints::Zero()};
  rus6::IkSolution ik_;
};

}  // namespace mechsim::rus6_plugin
