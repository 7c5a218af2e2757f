#include "mechsim/core/crba.hpp"

#include "mechsim/core/tree_kinematics.hpp"

namespace mechsim::core {

const Eigen::MatrixXd& crba(const KinematicTree& model, TreeData& d, const Eigen::VectorXd& q) {
  forwardKinematics(model, d, q);
  for (int i = 0; i < model.bodyCount(); ++i) d.Ic[static_cast<std::size_t>(i)] = d.I0[static_cast<std::size_t>(i)];
  for (int i = model.bodyCount() - 1; i >= 0; --i) {
    const TreeBody& b = model.body(i);
    const auto k = static_cast<std::size_t>(i);
    if (b.parent >= 0) d.Ic[static_cast<std::size_t>(b.parent)] += d.Ic[k];
    const int n = model.jointDofs(i);
    if (n == 0) continue;
    // F = Ic_i S_i is the force that moves the composite of i's subtree; project it on every joint
    // from i up to the root.
    const Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6> F = d.Ic[k] * d.S[k].leftCols(n);
    for (int j = i; j >= 0; j = model.body(j).parent) {
      const int nj = model.jointDofs(j);
      if (nj == 0) continue;
      const int vj = model.body(j).vIndex;
      d.M.block(vj, b.vIndex, nj, n) = d.S[static_cast<std::size_t>(j)].leftCols(nj).transpose() * F;
      if (j != i) d.M.block(b.vIndex, vj, n, nj) = d.M.block(vj, b.vIndex, nj, n).transpose();
    }
  }
  return d.M;
}

}  // namespace mechsim::core
