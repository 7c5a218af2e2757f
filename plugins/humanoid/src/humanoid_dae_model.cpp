#include "mechsim/humanoid_plugin/humanoid_dae_model.hpp"

#include "mechsim/core/tree_kinematics.hpp"

namespace mechsim::humanoid_plugin {

namespace {

humanoid::HumanoidSystem welded(const humanoid::HumanoidModel& model, humanoid::Side stance) {
  humanoid::HumanoidSystem system(model);
  system.setSupport(stance, {});
  return system;
}

}  // namespace

HumanoidDaeModel::HumanoidDaeModel(const humanoid::HumanoidModel& model, humanoid::Side stance)
    : HumanoidSystemHolder{welded(model, stance)}, GglDaeModel(system), model_(model), stance_(stance) {}

void HumanoidDaeModel::anchorAt(const JointState& joints) const {
  core::TreeData d(model_.tree());
  core::forwardKinematics(model_.tree(), d, joints.q);
  system.setSupport(stance_, humanoid::StanceWeld(model_).pose(d, stance_));
}

void HumanoidDaeModel::accelerations(const JointState& joints, const Eigen::VectorXd& u, Eigen::VectorXd& a) const {
  anchorAt(joints);
  Eigen::VectorXd lambda;
  ggl().accelerations(0.0, joints.q, joints.v, u, a, lambda);
}

}  // namespace mechsim::humanoid_plugin
