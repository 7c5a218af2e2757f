#include "mechsim/rus6_plugin/ik_component.hpp"

#include "mechsim/rus6/thesis_trajectory.hpp"

namespace mechsim::rus6_plugin {

IkComponent::IkComponent()
    : Rus6Component(kKind, kDescription), task_{rus6::thesisStartPose(), rus6::Vector6d::Zero(), rus6::Vector6d::Zero()} {
  const char* jointPorts[3] = {"joints", "joint_rates", "joint_accelerations"};
  std::vector<ValueRef> upTo;  // inputs of this level and below: the feedthrough of its outputs
  for (int level = 0; level < 3; ++level) {
    const std::vector<ValueRef> inputs = declareTaskInput(level, task_[level]);
    upTo.insert(upTo.end(), inputs.begin(), inputs.end());
    std::vector<ValueRef> out;
    const auto joints = jointNames(kLevels[level].suffix);
    for (int k = 0; k < rus6::kJointCoordinates; ++k)
      out.push_back(addOutput(joints[k], &joints_[level][k], kLevels[level].angle, "joint coordinate (rus6.md §2)",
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
