#include "mechsim/humanoid/humanoid_system.hpp"

#include "mechsim/core/crba.hpp"
#include "mechsim/core/rnea.hpp"
#include "mechsim/core/tree_energy.hpp"
#include "mechsim/core/tree_kinematics.hpp"

namespace mechsim::humanoid {

namespace {

// ½ G(q) for world-frame ω: q̇_quat = ½ [−q_vᵀ; q_w 1 − skew(q_v)] ω (q as given, not normalised).
Eigen::Matrix<double, 4, 3> quaternionRate(core::ConstVectorRef q) {
  Eigen::Matrix<double, 4, 3> G;
  G.row(0) = -0.5 * q.segment<3>(1).transpose();
  G.bottomRows<3>() = 0.5 * (q[0] * Eigen::Matrix3d::Identity() - core::skew(q.segment<3>(1)));
  return G;
}

}  // namespace

HumanoidSystem::HumanoidSystem(const HumanoidModel& model)
    : model_(model), weld_(model), data_(model.tree()), qv_(kNq), vv_(kNv), av_(kNv) {
  for (Side s : {Side::left, Side::right})
    if (model.toeLocked(s)) toeColumn_[lockedToes_++] = model.leg(s).v0 + 6;
}

void HumanoidSystem::setSupport(std::optional<Side> stance, const WeldTarget& target) {
  stance_ = stance;
  target_ = target;
}

void HumanoidSystem::kinematics(core::ConstVectorRef q) const {
  if (kinematicsQ_.size() == q.size() && kinematicsQ_ == q) return;
  qv_ = q;
  core::forwardKinematics(model_.tree(), data_, qv_);
  kinematicsQ_ = q;
}

void HumanoidSystem::positionRate(core::ConstVectorRef q, core::ConstVectorRef v, core::VectorRef qdot) const {
  qdot.head<4>() = quaternionRate(q) * v.head<3>();
  qdot.tail<kNv - 3>() = v.tail<kNv - 3>();
}

void HumanoidSystem::constraints(core::ConstVectorRef q, core::VectorRef phi) const {
  kinematics(q);
  int row = 0;
  if (stance_) {
    phi.head<6>() = weld_.residual(data_, *stance_, target_);
    row = 6;
  }
  for (int k = 0; k < lockedToes_; ++k) {
    const Side s = toeColumn_[k] == model_.leg(Side::left).v0 + 6 ? Side::left : Side::right;
    phi[row + k] = q[toeColumn_[k] + 1] - model_.toeLockValue(s);  // q has one entry more than ν
  }
}

void HumanoidSystem::velocityJacobian(Eigen::MatrixXd& J) const {
  J.setZero(constraintSize(), kNv);
  int row = 0;
  if (stance_) {
    weld_.jacobian(data_, *stance_, JS_);
    weld_.residualJacobian(data_, *stance_, target_, JS_, JPhi_);
    J.topRows<6>() = JPhi_;
    row = 6;
  }
  for (int k = 0; k < lockedToes_; ++k) J(row + k, toeColumn_[k]) = 1.0;
}

void HumanoidSystem::constraintJacobians(core::ConstVectorRef q, Eigen::MatrixXd& phiQ, Eigen::MatrixXd& J) const {
  kinematics(q);
  velocityJacobian(J);
  phiQ.resize(J.rows(), kNq);
  // Φ depends on quat/|quat| only: Φ_quat = J_ω · 4 G_quatᵀ/|quat|² (G_quatᵀ G_quat = |quat|²/4 · 1).
  phiQ.leftCols<4>().noalias() = (4.0 / q.head<4>().squaredNorm()) * J.leftCols<3>() * quaternionRate(q).transpose();
  phiQ.rightCols<kNq - 4>() = J.rightCols<kNv - 3>();
}

void HumanoidSystem::motionResidual(double, core::ConstVectorRef q, core::ConstVectorRef v, core::ConstVectorRef vdot,
                                    core::ConstVectorRef u, core::VectorRef r) const {
  qv_ = q;
  vv_ = v;
  av_ = vdot;
  r = core::rnea(model_.tree(), data_, qv_, vv_, av_);
  r.tail<kJoints>() -= u;
}

void HumanoidSystem::inputForces(double, core::ConstVectorRef, core::ConstVectorRef, core::ConstVectorRef u,
                                 core::VectorRef Bu) const {
  Bu.head(Bu.size() - kJoints).setZero();  // the floating base is not actuated
  Bu.tail<kJoints>() = u;
}

void HumanoidSystem::massMatrix(core::ConstVectorRef q, Eigen::MatrixXd& M) const {
  qv_ = q;
  kinematicsQ_.resize(0);  // crba writes R and p its own way
  M = core::crba(model_.tree(), data_, qv_);
}

void HumanoidSystem::jacobianRateTimesVelocity(core::ConstVectorRef q, core::ConstVectorRef v,
                                               core::VectorRef jdotV) const {
  jdotV.setZero();
  if (!stance_) return;  // the toe rows are constant
  qv_ = q;
  vv_ = v;
  av_.setZero();
  core::forwardKinematics(model_.tree(), data_, qv_, vv_, av_);
  kinematicsQ_ = q;
  const core::Vector6d bias = weld_.velocityProduct(data_, *stance_);
  const Eigen::Matrix3d E = weld_.pose(data_, *stance_).Q * target_.Q.transpose();
  const Eigen::Vector3d w = data_.V[static_cast<std::size_t>(model_.leg(*stance_).toes)].head<3>();
  const Eigen::Matrix3d Edot = core::skew(w) * E;
  jdotV.head<3>() = 0.5 * (E.trace() * Eigen::Matrix3d::Identity() - E) * bias.head<3>() +
                    0.5 * (Edot.trace() * Eigen::Matrix3d::Identity() - Edot) * w;
  jdotV.segment<3>(3) = bias.tail<3>();
}

double HumanoidSystem::energy(core::ConstVectorRef q, core::ConstVectorRef v) const {
  qv_ = q;
  vv_ = v;
  core::forwardKinematics(model_.tree(), data_, qv_, vv_);
  kinematicsQ_ = q;
  return core::kineticEnergy(model_.tree(), data_) + core::potentialEnergy(model_.tree(), data_);
}

core::Vector6d HumanoidSystem::groundWrench(core::ConstVectorRef q, core::ConstVectorRef lambda) const {
  core::Vector6d w = core::Vector6d::Zero();
  if (!stance_) return w;
  kinematics(q);
  const Eigen::Matrix3d E = weld_.pose(data_, *stance_).Q * target_.Q.transpose();
  w.head<3>() = 0.5 * (E.trace() * Eigen::Matrix3d::Identity() - E).transpose() * lambda.head<3>();
  w.tail<3>() = lambda.segment<3>(3);
  return w;
}

}  // namespace mechsim::humanoid
