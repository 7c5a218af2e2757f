#include "mechsim/humanoid/inverse_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/LU>

#include "mechsim/core/rnea.hpp"
#include "mechsim/core/tree_jacobian.hpp"
#include "mechsim/core/tree_kinematics.hpp"

namespace mechsim::humanoid {

HumanoidInverseDynamics::HumanoidInverseDynamics(const HumanoidModel& model, IdMethod method)
    : model_(model),
      method_(method),
      noc_(model),
      data_(model.tree()),
      fext_(static_cast<std::size_t>(kBodyCount), core::Vector6d::Zero()),
      wE_(Eigen::VectorXd::Zero(6 * kBodyCount)),
      J_(6, kNv) {}

Eigen::VectorXd HumanoidInverseDynamics::bias(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                              const Eigen::VectorXd& vdot, const bool thesisForce[2]) {
  const HumanoidParameters& p = model_.parameters();
  core::forwardKinematics(model_.tree(), data_, q);
  wE_.setZero();
  for (auto& f : fext_) f.setZero();
  for (Side s : {Side::left, Side::right}) {
    if (!thesisForce[static_cast<int>(s)]) continue;
    // E20: F = (0, 0, +thesis.force) world at p_G,toes + Q_15 offset, M = 0.
    const int toes = model_.leg(s).toes;
    const auto k = static_cast<std::size_t>(toes);
    const Eigen::Vector3d F(0.0, 0.0, p.thesisForce);
    const Eigen::Vector3d P = data_.com[k] + data_.R[k] * p.thesisForceOffset;
    wE_.segment<3>(6 * toes) = (P - data_.com[k]).cross(F);
    wE_.segment<3>(6 * toes + 3) = F;
    fext_[k] = core::spatialForceAt(P, Eigen::Vector3d::Zero(), F);
  }
  if (method_ == IdMethod::rnea) return core::rnea(model_.tree(), data_, q, v, vdot, &fext_);
  noc_.update(q, v, p.thesisTdot);
  return noc_.b(vdot, wE_);
}

void evaluateContact(const HumanoidParameters& p, const Eigen::Vector3d& S, const Eigen::Matrix3d& Q12, ContactWrench& w) {
  const Eigen::Vector3d n = Q12.transpose() * w.moment, f = Q12.transpose() * w.force;
  w.normalPositive = f.z() > p.minNormalForce;
  const Eigen::Vector3d local = w.normalPositive ? Eigen::Vector3d(-n.y() / f.z(), n.x() / f.z(), 0.0)
                                                 : Eigen::Vector3d::Zero();
  w.copDefined = w.normalPositive && local.allFinite();
  if (w.copDefined) {
    w.cop = S + Q12 * local;
    w.soleMargin = std::min({local.x() + p.soleHeel, p.soleToe - local.x(), p.soleHalfWidth - std::abs(local.y())});
  } else {
    w.cop = S;
    w.soleMargin = -std::numeric_limits<double>::infinity();
  }
  w.copInsideSole = w.soleMargin >= 0.0;
  w.withinFriction = std::hypot(f.x(), f.y()) <= p.friction * std::max(f.z(), 0.0);
}

void HumanoidInverseDynamics::compute(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& vdot,
                                      const bool stance[2], InverseDynamicsResult& r) {
  const bool thesis = model_.parameters().idMode == IdMode::thesis;
  const bool none[2] = {false, false};
  const Eigen::VectorXd b = bias(q, v, vdot, thesis ? stance : none);
  r.warning.clear();
  r.foot[0] = r.foot[1] = ContactWrench{};
  r.tau = b.tail<kJoints>();
  r.baseResidual = b.head<6>();
  if (thesis) return;

  const int nStance = int(stance[0]) + int(stance[1]);
  if (nStance == 0) {
    std::ostringstream os;
    os << "humanoid inverse dynamics: no stance foot; base residual |b[0:6]| = " << r.baseResidual.norm();
    r.warning = os.str();
    return;
  }
  // data_ holds the world poses of q: from bias's forward kinematics, which RNEA with foot loads
  // rewrites by the same joint transforms.
  const Eigen::Vector3d c = q.segment<3>(4);
  // Per stance foot: the base block of J_Sᵀ maps λ = [n_S; f] to [n_S + (S − c) × f; f].
  Eigen::Matrix<double, 6, 12> Abase = Eigen::Matrix<double, 6, 12>::Zero();
  Eigen::Matrix<double, 12, 1> weight = Eigen::Matrix<double, 12, 1>::Zero();
  Eigen::Vector3d S[2];
  for (Side s : {Side::left, Side::right}) {
    const int i = static_cast<int>(s);
    S[i] = data_.p[static_cast<std::size_t>(model_.leg(s).ankleGhost)] +
           data_.R[static_cast<std::size_t>(model_.leg(s).foot)] * model_.soleOffset();
    if (!stance[i]) continue;
    Abase.block<3, 3>(0, 6 * i).setIdentity();
    Abase.block<3, 3>(0, 6 * i + 3) = core::skew(S[i] - c);
    Abase.block<3, 3>(3, 6 * i + 3).setIdentity();
    const double l = model_.parameters().dsLength;
    weight.segment<3>(6 * i).setConstant(l * l);  // moments weighted by 1/ℓ² in the norm
    weight.segment<3>(6 * i + 3).setOnes();
  }
  Eigen::Matrix<double, 12, 1> lambda;
  if (nStance == 1) {
    const int i = stance[0] ? 0 : 1;
    lambda.setZero();
    lambda.segment<3>(6 * i + 3) = b.segment<3>(3);
    lambda.segment<3>(6 * i) = b.head<3>() - (S[i] - c).cross(lambda.segment<3>(6 * i + 3));
  } else {
    // Minimum weighted norm: λ = W⁻¹Aᵀ (A W⁻¹ Aᵀ)⁻¹ b_base.
    const Eigen::Matrix<double, 12, 6> WAt = weight.asDiagonal() * Abase.transpose();
    lambda = WAt * (Abase * WAt).partialPivLu().solve(b.head<6>());
    r.warning = "humanoid inverse dynamics: double support is statically indeterminate; minimum-norm split";
  }
  for (Side s : {Side::left, Side::right}) {
    const int i = static_cast<int>(s);
    if (!stance[i]) continue;
    ContactWrench& w = r.foot[i];
    w.active = true;
    w.moment = lambda.segment<3>(6 * i);
    w.force = lambda.segment<3>(6 * i + 3);
    core::pointJacobian(model_.tree(), data_, model_.leg(s).toes, S[i], J_);
    const Eigen::Matrix<double, 6, 1> li = lambda.segment<6>(6 * i);
    r.tau -= (J_.transpose() * li).tail<kJoints>();
    r.baseResidual -= (J_.transpose() * li).head<6>();
    evaluateContact(model_.parameters(), S[i], data_.R[static_cast<std::size_t>(model_.leg(s).foot)], w);
    if (!w.normalPositive && r.warning.empty())
      r.warning = std::string("humanoid inverse dynamics: ") + sideName(s) +
                  " foot would lift (normal force <= contact.min_normal_force): ZMP undefined";
  }
}

}  // namespace mechsim::humanoid
