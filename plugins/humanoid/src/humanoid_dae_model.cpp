#include "mechsim/humanoid_plugin/humanoid_dae_model.hpp"

#include "mechsim/core/tree_kinematics.hpp"
#include "mechsim/sdk/guard.hpp"

namespace mechsim::humanoid_plugin {

namespace {

humanoid::HumanoidSystem& welded(humanoid::HumanoidSystem& system, humanoid::Side stance) {
  system.setSupport(stance, {});
  return system;
}

}  // namespace

HumanoidDaeModel::HumanoidDaeModel(const humanoid::HumanoidModel& model, humanoid::Side stance)
    : model_(model), stance_(stance), system_(model), dae_(welded(system_, stance)) {}

void HumanoidDaeModel::weldAtCurrentPose(const Eigen::VectorXd& q) const {
  core::TreeData d(model_.tree());
  core::forwardKinematics(model_.tree(), d, q);
  system_.setSupport(stance_, humanoid::StanceWeld(model_).pose(d, stance_));
}

Outcome HumanoidDaeModel::residual(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp,
                                   const Eigen::VectorXd& u, Eigen::VectorXd& r) const noexcept {
  return sdk::guardOutcome("humanoid DAE residual", [&] {
    r.resize(dae_.size());
    dae_.residual(t, y, yp, u, r);
  });
}

Outcome HumanoidDaeModel::consistentInitialValues(const JointState& joints, const Eigen::VectorXd& u,
                                                  Eigen::VectorXd& y, Eigen::VectorXd& yp) const noexcept {
  return sdk::guardOutcome("humanoid DAE consistentInitialValues", [&] {
    weldAtCurrentPose(joints.q);
    dae_.consistentValues(0.0, joints.q, joints.v, u, y, yp);
  });
}

Outcome HumanoidDaeModel::jointState(const Eigen::VectorXd& y, const Eigen::VectorXd& yp,
                                     JointState& joints) const noexcept {
  return sdk::guardOutcome("humanoid DAE jointState", [&] {
    joints.q = y.head(humanoid::kNq);
    joints.v = y.segment(humanoid::kNq, humanoid::kNv);
    joints.a = yp.segment(humanoid::kNq, humanoid::kNv);
  });
}

double HumanoidDaeModel::constraintResidual(const Eigen::VectorXd& y) const noexcept {
  try {
    return dae_.constraintResidual(y);
  } catch (...) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

double HumanoidDaeModel::energy(const Eigen::VectorXd& y) const noexcept {
  try {
    return dae_.energy(y);
  } catch (...) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

void HumanoidDaeModel::accelerations(const JointState& joints, const Eigen::VectorXd& u, Eigen::VectorXd& a) const {
  weldAtCurrentPose(joints.q);
  Eigen::VectorXd lambda;
  dae_.accelerations(0.0, joints.q, joints.v, u, a, lambda);
}

}  // namespace mechsim::humanoid_plugin
