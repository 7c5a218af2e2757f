#pragma once
// The stance-foot weld (humanoid.md §10.4, §11.2): the toes body of the stance leg fixed to the ground,
// referred to its sole point S. Kinematics shared by physical-mode inverse dynamics and the forward
// DAE: the 6 × 28 Jacobian J_S (angular rows of the toes body, velocity of S on it), the velocity
// product J̇_S ν, the position residual [vect(Q Q*ᵀ); S − S*] and its exact velocity Jacobian.
#include "mechsim/humanoid/humanoid_model.hpp"

namespace mechsim::humanoid {

// The pose the stance toes frame is welded at.
struct WeldTarget {
  Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();  // toes frame Q*
  Eigen::Vector3d S = Eigen::Vector3d::Zero();      // sole point S*
};

class StanceWeld {
 public:
  explicit StanceWeld(const HumanoidModel& model);

  // Current pose of the side's toes frame and sole point, after forwardKinematics(q) into data.
  WeldTarget pose(const core::TreeData& data, Side s) const;
  // J_S (6 × 28) after forwardKinematics(q) into data.
  void jacobian(const core::TreeData& data, Side s, Eigen::MatrixXd& J) const;
  // J̇_S ν: [α; a_S] of the toes body at S with ν̇ = 0, after forwardKinematics(q, ν, 0) into data.
  core::Vector6d velocityProduct(const core::TreeData& data, Side s) const;
  // Φ_w = [vect(Q_toes Q*ᵀ); S − S*] with vect(A) = ½[A32 − A23, A13 − A31, A21 − A12] (thesis §3.3.3).
  core::Vector6d residual(const core::TreeData& data, Side s, const WeldTarget& target) const;
  // dΦ_w/dt = J_Φ ν with J_Φ = [½(tr E 1 − E) J_ang; J_lin], E = Q_toes Q*ᵀ; J is J_S.
  void residualJacobian(const core::TreeData& data, Side s, const WeldTarget& target, const Eigen::MatrixXd& J,
                        Eigen::MatrixXd& JPhi) const;

  // Replaces a[0:6] (the pelvis acceleration) by the one that keeps the stance toes at rest given
  // the joint accelerations a[6:28]: J_base a_base = −(J_joints a_joints + J̇_S ν).
  void setBaseAcceleration(const Eigen::VectorXd& q, const Eigen::VectorXd& v, Side s, Eigen::VectorXd& a);

 private:
  const HumanoidModel& model_;
  core::TreeData data_;  // scratch of setBaseAcceleration
  Eigen::MatrixXd J_;
};

}  // namespace mechsim::humanoid
