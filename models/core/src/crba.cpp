#include "mechsim/core/crba.hpp"

#include "mechsim/core/argument_checks.hpp"
#include "mechsim/core/joint_transforms.hpp"

namespace mechsim::core {

const Eigen::MatrixXd& crba(const KinematicTree& model, TreeData& d, const Eigen::VectorXd& q) {
  checkTreeArguments("crba", model, d, q, {});
  jointTransforms(model, d, q, true);
  for (int i = 0; i < model.bodyCount(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    d.Ic[k] = model.spatialInertia(i);
    if (model.body(i).joint != JointType::revolute) continue;
    const Eigen::Vector3d axis = d.R[k] * model.body(i).axis;
    d.Sw[k] << axis, d.p[k].cross(axis);
  }
  for (int i = model.bodyCount() - 1; i >= 0; --i) {
    const TreeBody& b = model.body(i);
    const auto k = static_cast<std::size_t>(i);
    // Composite inertias in body coordinates (children have larger indices, so Ic_i is complete).
    if (b.parent >= 0)
      withAxis(d.Xup[k].axis, [&](auto tag) {
        d.Ic[static_cast<std::size_t>(b.parent)] += d.Ic[k].transposeTransformed<decltype(tag)::value>(d.Xup[k]);
      });
    const SpatialInertia& Ic = d.Ic[k];
    if (b.joint == JointType::freeFlyer) {
      // Sᵀ Ic S with S = diag(E, E): Ic with world-aligned axes. A free flyer is a root, so this
      // block is all its own column contributes.
      const Matrix6d I = Ic.matrix();
      const Eigen::Matrix3d& E = d.Xup[k].E;
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c)
          d.M.block<3, 3>(b.vIndex + 3 * r, b.vIndex + 3 * c).noalias() =
              E.transpose() * I.block<3, 3>(3 * r, 3 * c) * E;
      continue;
    }
    if (b.joint != JointType::revolute) continue;
    // F = Ic S moves the composite of i's subtree; Sⱼᵀ F for every joint j from i to the root.
    // Rows of ancestors are dot products in world coordinates, so F changes frame only once.
    const Eigen::Vector3d& axis = b.axis;
    const Eigen::Vector3d n = Ic.I * axis, f = cross(axis, Ic.h);
    d.M(b.vIndex, b.vIndex) = axis.dot(n);
    Vector6d F;
    F.tail<3>().noalias() = d.R[k] * f;
    F.head<3>().noalias() = d.R[k] * n;
    F.head<3>() += cross(d.p[k], F.tail<3>());
    for (int j = b.parent; j >= 0; j = model.body(j).parent) {
      const TreeBody& bj = model.body(j);
      if (bj.joint == JointType::revolute) {
        d.M(bj.vIndex, b.vIndex) = d.M(b.vIndex, bj.vIndex) = d.Sw[static_cast<std::size_t>(j)].dot(F);
      } else if (bj.joint == JointType::freeFlyer) {
        // Sᵀ F = [n_O − p × f; f]: the moment about the free flyer's origin.
        d.M.block<3, 1>(bj.vIndex, b.vIndex) = F.head<3>() - cross(d.p[static_cast<std::size_t>(j)], F.tail<3>());
        d.M.block<3, 1>(bj.vIndex + 3, b.vIndex) = F.tail<3>();
        d.M.block<1, 6>(b.vIndex, bj.vIndex) = d.M.block<6, 1>(bj.vIndex, b.vIndex).transpose();
      }
    }
  }
  return d.M;
}

}  // namespace mechsim::core
