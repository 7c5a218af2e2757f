#include "mechsim/core/joint_transforms.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace mechsim::core {

namespace {

// Rotation of the body relative to its joint frame, transposed (joint → body coordinates):
// R_axis(q)ᵀ = cos q 1 − sin q [a] + (1 − cos q) a aᵀ, written out for a coordinate axis e_k.
Eigen::Matrix3d revoluteE(const KinematicTree& model, int i, double q) {
  const double s = std::sin(q), c = std::cos(q);
  Eigen::Matrix3d E;
  switch (model.axisIndex(i)) {
    case 0: E << 1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c; return E;
    case 1: E << c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c; return E;
    case 2: E << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0; return E;
    default: break;
  }
  const Eigen::Vector3d& a = model.body(i).axis;
  E.noalias() = (1.0 - c) * a * a.transpose();
  E.diagonal().array() += c;
  E(0, 1) += s * a.z();
  E(0, 2) -= s * a.y();
  E(1, 0) -= s * a.z();
  E(1, 2) += s * a.x();
  E(2, 0) += s * a.y();
  E(2, 1) -= s * a.x();
  return E;
}

}  // namespace

void jointTransforms(const KinematicTree& model, TreeData& d, const Eigen::VectorXd& q, bool worldPoses) {
  for (int i = 0; i < model.bodyCount(); ++i) {
    const TreeBody& b = model.body(i);
    const auto k = static_cast<std::size_t>(i);
    SpatialTransform& X = d.Xup[k];
    switch (b.joint) {
      case JointType::revolute:
        if (model.jointRotated(i)) {
          X.E.noalias() = revoluteE(model, i, q[b.qIndex]) * b.jointRotation.transpose();
          X.axis = -1;
        } else {
          X.E = revoluteE(model, i, q[b.qIndex]);
          X.axis = model.axisIndex(i);
        }
        X.r = b.jointOrigin;
        break;
      case JointType::fixed:
        X.E = b.jointRotation.transpose();
        X.r = b.jointOrigin;
        X.axis = -1;
        break;
      case JointType::freeFlyer: {
        const Eigen::Quaterniond quat(q[b.qIndex], q[b.qIndex + 1], q[b.qIndex + 2], q[b.qIndex + 3]);
        X.E = quat.normalized().toRotationMatrix().transpose();
        X.r = q.segment<3>(b.qIndex + 4);
        X.axis = -1;
        break;
      }
    }
    if (!worldPoses) continue;
    if (b.parent < 0) {
      d.R[k] = X.E.transpose();
      d.p[k] = X.r;
    } else {
      const auto pk = static_cast<std::size_t>(b.parent);
      withAxis(X.axis, [&](auto tag) { d.R[k] = X.orientation<decltype(tag)::value>(d.R[pk]); });
      d.p[k] = d.p[pk];
      d.p[k].noalias() += d.R[pk] * X.r;
    }
  }
}

}  // namespace mechsim::core
