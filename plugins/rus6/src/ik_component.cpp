#include "mechsim/rus6_plugin/ik_component.hpp"

#include "mechsim/rus6/thesis_trajectory.hpp"

namespace mechsim::rus6_plugin {

IkComponent::IkComponent()
    : Rus6Component(kKind, kDescription), task_{rus6::thesisStartPose(), rus6::Vector6d::Zero(), rus6::Vector6d::Zero()} {
  const char* units[3][2] = {{"m", "rad"}, {"m/s", "rad/s"}, {"m/s2", "rad/s2"}};
  const char* suffix[3] = {"", "_dot", "_ddot"};
  const char* ports[3] = {"pose", "velocity", "acceleration"};
  const char* jointPorts[3] = {"joints", "joint_rates", "joint_accelerations"};
  std::vector<ValueRef> upTo;  // inputs of this level and below: the feedthrough of its outputs
  for (int level = 0; level < 3; ++level) {
    std::vector<ValueRef> port;
    const auto names = taskNames(suffix[level]);
    for (int c = 0; c < 6; ++c)
      port.push_back(addInput(names[c], &task_[level][c], units[level][c / 3], "platform task coordinate (Z-Y-Z angles)"));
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

void IkComponent::evaluateOutputs() {
  const rus6::PlatformMotion m = rus6::platformMotionFromZyz(task_[0], task_[1], task_[2]);
  rus6::inverseKinematics(model(), m, branch(), rus6::IkLevel::acceleration, ik_);
  for (int level = 0; level < 3; ++level) joints_[level] = rus6::jointVector(ik_, level);
}

}  // namespace mechsim::rus6_plugin
