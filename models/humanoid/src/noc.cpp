#include "mechsim/humanoid/noc.hpp"

#include "mechsim/core/tree_kinematics.hpp"

namespace mechsim::humanoid {

NocDynamics::NocDynamics(const HumanoidModel& model)
    : model_(model), data_(model.tree()), T_(6 * kBodyCount, kNv), Tdot_(6 * kBodyCount, kNv) {}

void NocDynamics::update(const Eigen::VectorXd& q, const Eigen::VectorXd& v, bool thesisTdot) {
  const core::KinematicTree& tree = model_.tree();
  core::forwardKinematics(tree, data_, q, v);
  v_ = v;
  T_.setZero();
  Tdot_.setZero();
  const Eigen::Vector3d c = data_.p[0];
  const Eigen::Vector3d vc = v.segment<3>(3);
  for (int k = 0; k < kBodyCount; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const Eigen::Vector3d G = data_.com[kk];
    const Eigen::Vector3d wk = data_.V[kk].head<3>();
    const Eigen::Vector3d vG = data_.V[kk].tail<3>() + wk.cross(G);
    // Base rotation about world axis e_i: [e_i; e_i × (G − c)], derivative [0; e_i × (v_G − v_c)].
    // Base translation: [0; e_i], constant.
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(i);
      T_.block<3, 1>(6 * k, i) = e;
      T_.block<3, 1>(6 * k + 3, i) = e.cross(G - c);
      Tdot_.block<3, 1>(6 * k + 3, i) = e.cross(vG - vc);
      T_.block<3, 1>(6 * k + 3, 3 + i) = e;
    }
    // Joint j on the path from the pelvis to k: [a_j; a_j × (G − p_j)], derivative
    // [ȧ; ȧ × r + a × ṙ] with ȧ = ω_parent × a, r = G − p_j, ṙ = v_G − v(p_j).
    for (int j = k; j > 0; j = tree.body(j).parent) {
      const auto jj = static_cast<std::size_t>(j);
      const int col = tree.body(j).vIndex;
      const Eigen::Vector3d a = data_.S[jj].col(0).head<3>();
      const Eigen::Vector3d pj = data_.p[jj];
      const Eigen::Vector3d wParent = data_.V[static_cast<std::size_t>(tree.body(j).parent)].head<3>();
      const Eigen::Vector3d vpj = data_.V[jj].tail<3>() + data_.V[jj].head<3>().cross(pj);
      const Eigen::Vector3d r = G - pj, rdot = vG - vpj;
      T_.block<3, 1>(6 * k, col) = a;
      T_.block<3, 1>(6 * k + 3, col) = a.cross(r);
      const Eigen::Vector3d adot = thesisTdot ? Eigen::Vector3d::Zero() : Eigen::Vector3d(wParent.cross(a));
      Tdot_.block<3, 1>(6 * k, col) = adot;
      Tdot_.block<3, 1>(6 * k + 3, col) = adot.cross(r) + a.cross(rdot);
    }
  }
}

Eigen::MatrixXd NocDynamics::generalizedInertia() const {
  Eigen::MatrixXd MT(6 * kBodyCount, kNv);
  for (int k = 0; k < kBodyCount; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const core::BodyInertia& in = model_.tree().body(k).inertia;
    const Eigen::Matrix3d IG = data_.R[kk] * in.inertia * data_.R[kk].transpose();
    MT.middleRows<3>(6 * k) = IG * T_.middleRows<3>(6 * k);
    MT.middleRows<3>(6 * k + 3) = in.mass * T_.middleRows<3>(6 * k + 3);
  }
  return T_.transpose() * MT;
}

Eigen::VectorXd NocDynamics::b(const Eigen::VectorXd& vdot, const Eigen::VectorXd& wE) const {
  const Eigen::VectorXd t = T_ * v_, tdot = T_ * vdot + Tdot_ * v_;
  const Eigen::Vector3d g = model_.tree().gravity();
  Eigen::VectorXd w(6 * kBodyCount);  // M ṫ + W M t − w^G − w^E, body by body
  for (int k = 0; k < kBodyCount; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const core::BodyInertia& in = model_.tree().body(k).inertia;
    const Eigen::Matrix3d IG = data_.R[kk] * in.inertia * data_.R[kk].transpose();
    const Eigen::Vector3d wk = t.segment<3>(6 * k);
    w.segment<3>(6 * k) = IG * tdot.segment<3>(6 * k) + wk.cross(IG * wk);
    w.segment<3>(6 * k + 3) = in.mass * (tdot.segment<3>(6 * k + 3) - g);
  }
  w -= wE;
  return T_.transpose() * w;
}

}  // namespace mechsim::humanoid
