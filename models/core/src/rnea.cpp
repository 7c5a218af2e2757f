#include "mechsim/core/rnea.hpp"

#include "mechsim/core/tree_kinematics.hpp"

namespace mechsim::core {

const Eigen::VectorXd& rnea(const KinematicTree& model, TreeData& d, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                            const std::vector<Vector6d>* fext) {
  forwardKinematics(model, d, q, v, a);
  Vector6d gravity;
  gravity << Eigen::Vector3d::Zero(), model.gravity();
  for (int i = 0; i < model.bodyCount(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    // Newton–Euler about O: f = I (A − a_g) + V ×* (I V) − f_ext.
    d.f[k] = d.I0[k] * (d.A[k] - gravity) + forceCross(d.V[k], d.I0[k] * d.V[k]);
    if (fext) d.f[k] -= (*fext)[k];
  }
  for (int i = model.bodyCount() - 1; i >= 0; --i) {
    const TreeBody& b = model.body(i);
    const auto k = static_cast<std::size_t>(i);
    const int n = model.jointDofs(i);
    if (n > 0) d.tau.segment(b.vIndex, n) = d.S[k].leftCols(n).transpose() * d.f[k];
    if (b.parent >= 0) d.f[static_cast<std::size_t>(b.parent)] += d.f[k];
  }
  return d.tau;
}

const Eigen::VectorXd& nonLinearEffects(const KinematicTree& model, TreeData& data, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& v, const std::vector<Vector6d>* fext) {
  return rnea(model, data, q, v, data.zeroAcceleration, fext);
}

}  // namespace mechsim::core
