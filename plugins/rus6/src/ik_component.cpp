// rus6.ik: platform pose, Z-Y-Z rates and accelerations in; all 36 joint positions, rates and
// accelerations out (closed-form IK, rus6.md §5). Stateless: every output is direct feedthrough.
#include "mechsim/rus6/joint_space.hpp"
#include "mechsim/rus6/thesis_trajectory.hpp"
#include "mechsim/rus6_plugin/components.hpp"
#include "model_component.hpp"

namespace mechsim::rus6_plugin {

namespace {

class IkComponent final : public ModelComponent {
 public:
  IkComponent() : ModelComponent("rus6.ik", "rus6 inverse kinematics: platform pose, velocity, acceleration -> all joints") {
    const char* units[3][2] = {{"m", "rad"}, {"m/s", "rad/s"}, {"m/s2", "rad/s2"}};
    const char* suffix[3] = {"", "_dot", "_ddot"};
    const char* ports[3] = {"pose", "velocity", "acceleration"};
    const char* jointPorts[3] = {"joints", "joint_rates", "joint_accelerations"};
    std::vector<ValueRef> upTo;  // inputs of this level and below: the feedthrough of its outputs
    for (int level = 0; level < 3; ++level) {
      std::vector<ValueRef> port;
      const auto names = taskNames(suffix[level]);
      for (int c = 0; c < 6; ++c) port.push_back(addInput(names[c], &task_[level][c], units[level][c / 3], "platform task coordinate (Z-Y-Z angles)"));
      addPort(ports[level], Causality::input, port);
      upTo.insert(upTo.end(), port.begin(), port.end());
      std::vector<ValueRef> out;
      const auto joints = jointNames(suffix[level]);
      for (int k = 0; k < rus6::kJointCoordinates; ++k)
        out.push_back(addOutput(joints[k], &joints_[level][k], units[level][1], "joint coordinate (rus6.md §2)",
                                sdk::dependsOn(upTo)));
      addPort(jointPorts[level], Causality::output, out);
    }
  }

 private:
  void evaluateOutputs() override {
    const rus6::PlatformMotion m = rus6::platformMotionFromZyz(task_[0], task_[1], task_[2]);
    rus6::inverseKinematics(model(), m, branch(), rus6::IkLevel::acceleration, ik_);
    for (int level = 0; level < 3; ++level) joints_[level] = rus6::jointVector(ik_, level);
  }
  void step(double, double) override {}

  // Start values: at rest at the home pose (0, 0, 0.3) m, inside the workspace.
  rus6::Vector6d task_[3] = {rus6::thesisStartPose(), rus6::Vector6d::Zero(), rus6::Vector6d::Zero()};
  using Joints = Eigen::Matrix<double, rus6::kJointCoordinates, 1>;
  Joints joints_[3] = {Joints::Zero(), Joints::Zero(), Joints::Zero()};
  rus6::IkSolution ik_;
};

}  // namespace

std::unique_ptr<Component> makeIkComponent() { return std::make_unique<IkComponent>(); }

}  // namespace mechsim::rus6_plugin
