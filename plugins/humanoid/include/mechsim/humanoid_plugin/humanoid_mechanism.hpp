#pragma once
// The humanoid's Mechanism (interfaces/mechanism.hpp).
//   q (29): pelvis quaternion (w, x, y, z), pelvis position, 22 joints; ν (28): ω_c, v_c, joint rates.
//   Task (26): pelvis x, y, z, phi, theta, psi (ZYZ); left and right foot point (ik.foot_point) and
//   toes-frame ZYZ; the 8 upper-body joints (passed through). Task rates and accelerations are the
//   time derivatives of these (ZYZ rates are always accepted; FK reports ZYZ with a warning at θ ≈ 0).
//   Efforts: the 22 joint torques (toe locking torques included). Inverse dynamics, forward dynamics
//   and the DAE weld the stance foot of the parameter `mechanism.stance` (0 = left, 1 = right).
#include <memory>

#include "mechsim/humanoid/inverse_dynamics.hpp"
#include "mechsim/humanoid/leg_ik.hpp"
#include "mechsim/humanoid_plugin/humanoid_dae_model.hpp"
#include "mechsim/mechanism.hpp"

namespace mechsim::humanoid_plugin {

class HumanoidMechanism final : public Mechanism {
 public:
  HumanoidMechanism();

  const MechanismDescription& description() const noexcept override { return description_; }
  Outcome useParameterSet(const std::string& name) noexcept override;
  Outcome setParameter(const std::string& name, double value) noexcept override;
  Outcome inverseKinematics(const TaskState& task, const Branch& branch, JointState& joints) noexcept override;
  Outcome forwardKinematics(const JointState& joints, TaskState& task) noexcept override;
  Outcome inverseDynamics(const JointState& joints, const Eigen::VectorXd& externalLoad,
                          Efforts& efforts) noexcept override;
  Outcome forwardDynamics(const JointState& joints, const Eigen::VectorXd& actuated,
                          const Eigen::VectorXd& externalLoad, Eigen::VectorXd& a) noexcept override;
  Outcome energy(const JointState& joints, double& value) noexcept override;
  const DaeModel* dae() noexcept override { return dae_.get(); }
  const VisualDescription& visuals() const noexcept override { return visuals_; }
  Outcome bodyPoses(const JointState& joints, std::vector<BodyPose>& poses) noexcept override;
  std::vector<TaskState> samples() const override;
  int rejectedSamples() const noexcept override { return 1; }

 private:
  void rebuild();
  void checkSizes(const JointState& joints, bool withRates, bool withAccelerations) const;

  MechanismDescription description_;
  humanoid::HumanoidParameters parameters_;
  humanoid::Side stance_ = humanoid::Side::left;
  std::unique_ptr<humanoid::HumanoidModel> model_;
  std::unique_ptr<humanoid::LegIk> ik_;
  std::unique_ptr<humanoid::HumanoidInverseDynamics> id_;
  std::unique_ptr<HumanoidDaeModel> dae_;
  std::unique_ptr<core::TreeData> data_;
  VisualDescription visuals_;
};

}  // namespace mechsim::humanoid_plugin
