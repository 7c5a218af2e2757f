#pragma once
// The humanoid as a constrained system for the GGL DAE (humanoid.md §11.1–11.3), one support phase at a
// time: q (29, quaternion pelvis), ν (28), the stance-foot weld (6 rows, none in flight) and one row
// per locked toe; inputs u = the 22 joint torques (a locked toe's input adds to its locking torque).
//
// The quaternion norm is kept by the kinematics, not by a constraint (core::GglDae has no
// position-only rows yet): q̇_quat = ½ G(q) ω with G = [−q_vᵀ; q_w 1 − skew(q_v)] satisfies
// quatᵀ q̇_quat = 0, the GGL correction Φ_qᵀ μ is orthogonal to quat as well (Φ depends on the
// normalised quaternion only), and every rotation is computed from the normalised quaternion.
#include <optional>

#include "mechsim/core/ggl_dae.hpp"
#include "mechsim/humanoid/stance_weld.hpp"

namespace mechsim::humanoid {

class HumanoidSystem final : public core::ConstrainedSystem {
 public:
  explicit HumanoidSystem(const HumanoidModel& model);

  // The weld of `stance` at `target` (nullopt: no contact, flight). Changes constraintSize() only
  // between flight and contact.
  void setSupport(std::optional<Side> stance, const WeldTarget& target);
  std::optional<Side> stance() const noexcept { return stance_; }
  const WeldTarget& weldTarget() const noexcept { return target_; }
  const HumanoidModel& model() const noexcept { return model_; }
  // Rows of the locked toes in the constraint vector (after the 6 weld rows in contact).
  int lockedToes() const noexcept { return lockedToes_; }

  int positionSize() const override { return kNq; }
  int velocitySize() const override { return kNv; }
  int constraintSize() const override { return (stance_ ? 6 : 0) + lockedToes_; }
  int inputSize() const override { return kJoints; }
  void positionRate(core::ConstVectorRef q, core::ConstVectorRef v, core::VectorRef qdot) const override;
  void constraints(core::ConstVectorRef q, core::VectorRef phi) const override;
  // J = [½(tr E 1 − E) J_ang; J_S,lin; toe unit rows] (exact velocity Jacobian of Φ) and the exact
  // Φ_q = J · blockdiag(4 G_quatᵀ/|quat|², 1, 1), for which Φ_q G = J.
  void constraintJacobians(core::ConstVectorRef q, Eigen::MatrixXd& phiQ, Eigen::MatrixXd& J) const override;
  // RNEA: M ν̇ + h − [0_6; u].
  void motionResidual(double t, core::ConstVectorRef q, core::ConstVectorRef v, core::ConstVectorRef vdot,
                      core::ConstVectorRef u, core::VectorRef r) const override;
  void inputForces(double t, core::ConstVectorRef q, core::ConstVectorRef v, core::ConstVectorRef u,
                   core::VectorRef Bu) const override;
  void massMatrix(core::ConstVectorRef q, Eigen::MatrixXd& M) const override;  // CRBA
  void jacobianRateTimesVelocity(core::ConstVectorRef q, core::ConstVectorRef v, core::VectorRef jdotV) const override;
  double energy(core::ConstVectorRef q, core::ConstVectorRef v) const override;

  // Ground wrench [n about S; f] (world) on the stance foot from the weld multipliers λ[0:6]:
  // n = ½(tr E 1 − E)ᵀ λ_ang, f = λ_lin.
  core::Vector6d groundWrench(core::ConstVectorRef q, core::ConstVectorRef lambda) const;

 private:
  void kinematics(core::ConstVectorRef q) const;
  void velocityJacobian(Eigen::MatrixXd& J) const;  // after kinematics(q)

  const HumanoidModel& model_;
  StanceWeld weld_;
  std::optional<Side> stance_;
  WeldTarget target_;
  int lockedToes_ = 0;
  int toeColumn_[2] = {-1, -1};  // ν index of each locked toe, in constraint-row order
  mutable core::TreeData data_;
  mutable Eigen::MatrixXd JS_, JPhi_;
  mutable Eigen::VectorXd qv_, vv_, av_;  // Ref → VectorXd copies for the core algorithms
  // The q whose world-frame kinematics data_ holds (the residual asks for Φ and its Jacobians at
  // the same q); cleared by anything else that writes data_'s world frames.
  mutable Eigen::VectorXd kinematicsQ_;
};

}  // namespace mechsim::humanoid
