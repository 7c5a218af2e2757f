#include "mechsim/core/tree_jacobian.hpp"

#include "mechsim/core/argument_checks.hpp"

namespace mechsim::core {

void pointJacobian(const KinematicTree& model, const TreeData& data, int body, const Eigen::Vector3d& point,
                   Eigen::MatrixXd& J) {
  checkTreeData("pointJacobian", model, data);
  checkBodyIndex("pointJacobian", model, body);
  J.setZero(6, model.nv());
  const Eigen::Matrix3d P = skew(point);
  for (int j = body; j >= 0; j = model.body(j).parent) {
    const int n = model.jointDofs(j);
    if (n == 0) continue;
    const auto& S = data.S[static_cast<std::size_t>(j)];
    const int c = model.body(j).vIndex;
    J.block(0, c, 3, n) = S.topLeftCorner(3, n);
    // v_P = v_O + ω × P = v_O − P × ω.
    J.block(3, c, 3, n) = S.bottomLeftCorner(3, n) - P * S.topLeftCorner(3, n);
  }
}

}  // namespace mechsim::core
