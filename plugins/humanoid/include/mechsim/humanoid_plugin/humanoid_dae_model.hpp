#pragma once
// The humanoid's DaeModel (interfaces/mechanism.hpp) for one support phase: the GGL DAE of
// HumanoidSystem with the stance foot welded where consistentInitialValues finds it (the Mechanism
// contract has no schedule; the plant component and HumanoidForwardDynamics switch the support).
#include "mechsim/humanoid/humanoid_system.hpp"
#include "mechsim/mechanism.hpp"

namespace mechsim::humanoid_plugin {

class HumanoidDaeModel final : public DaeModel {
 public:
  HumanoidDaeModel(const humanoid::HumanoidModel& model, humanoid::Side stance);

  int size() const noexcept override { return dae_.size(); }
  int inputSize() const noexcept override { return humanoid::kJoints; }
  Eigen::VectorXd differentialIds() const override { return dae_.differentialIds(); }
  Outcome residual(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, const Eigen::VectorXd& u,
                   Eigen::VectorXd& r) const noexcept override;
  // Welds the stance foot at its pose in `joints`, then the KKT accelerations and weld forces.
  Outcome consistentInitialValues(const JointState& joints, const Eigen::VectorXd& u, Eigen::VectorXd& y,
                                  Eigen::VectorXd& yp) const noexcept override;
  Outcome jointState(const Eigen::VectorXd& y, const Eigen::VectorXd& yp, JointState& joints) const noexcept override;
  double constraintResidual(const Eigen::VectorXd& y) const noexcept override;
  double energy(const Eigen::VectorXd& y) const noexcept override;

  // Instantaneous accelerations with the stance foot welded where it is (Mechanism::forwardDynamics).
  void accelerations(const JointState& joints, const Eigen::VectorXd& u, Eigen::VectorXd& a) const;

 private:
  void weldAtCurrentPose(const Eigen::VectorXd& q) const;

  const humanoid::HumanoidModel& model_;
  humanoid::Side stance_;
  mutable humanoid::HumanoidSystem system_;  // its weld target follows the last joint state given
  core::GglDae dae_;
};

}  // namespace mechsim::humanoid_plugin
