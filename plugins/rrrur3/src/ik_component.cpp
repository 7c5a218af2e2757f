#include "mechsim/rrrur3_plugin/ik_component.hpp"

namespace mechsim::rrrur3_plugin {

IkComponent::IkComponent() : Rrrur3Component(kKind, kDescription) {
  declareModelParameters();
  declareBranchCodes();
  declareTaskInputs();
  const char* ports[3] = {"joint_position", "joint_velocity", "joint_acceleration"};
  const char* prefixes[3] = {"theta", "omega", "alpha"};
  const char* units[3] = {"rad", "rad/s", "rad/s2"};
  for (int p = 0; p < 3; ++p) {
    std::vector<ValueRef> refs;
    for (int k = 0; k < 18; ++k)
      refs.push_back(addOutput(jointName(k / 6, k % 6, prefixes[p]), &joints_[18 * p + k], units[p],
                               "joint coordinate of the IK solution", sdk::dependsOn(taskInputRefs_)));
    addPort(ports[p], Causality::output, refs);
  }
}

void IkComponent::evaluateOutputs() {
  const rrrur3::PlatformMotion m = desiredMotion();
  const JointVector q = rrrur3::inverseKinematics(model(), m.pose, codes());
  const JointVector qd = rrrur3::velocityIk(model(), q, m.twist());
  const JointVector qdd = rrrur3::accelerationIk(model(), q, qd, m.accelerations());
  Eigen::Map<JointVector>(joints_.data()) = q;
  Eigen::Map<JointVector>(joints_.data() + 18) = qd;
  Eigen::Map<JointVector>(joints_.data() + 36) = qdd;
}

}  // namespace mechsim::rrrur3_plugin
