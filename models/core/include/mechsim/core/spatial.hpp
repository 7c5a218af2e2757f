#pragma once
// Spatial (6-D) vectors in world (ground) coordinates, Featherstone's Plücker convention with the
// world origin O as reference point:
//   motion  V = [ω; v_O]   (v_O: velocity of the body point that is momentarily at O)
//   force   F = [n_O; f]   (n_O: moment about O)
// forwardKinematics and the Jacobians work in this frame. The cross products below are the same in
// any coordinates; rnea, crba and aba also use them on body-frame vectors (spatial_transform.hpp).
#include <Eigen/Core>

#include "mechsim/core/rotations.hpp"

namespace mechsim::core {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// a × b, written out and always inlined: the tree algorithms call it a dozen times per body, and
// GCC does not always inline Eigen's cross into them.
template <class A, class B>
EIGEN_ALWAYS_INLINE Eigen::Vector3d cross(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Motion cross product V ×m M (derivative of a motion vector M moving with velocity V).
EIGEN_ALWAYS_INLINE Vector6d motionCross(const Vector6d& V, const Vector6d& M) {
  Vector6d r;
  r.head<3>() = cross(V.head<3>(), M.head<3>());
  r.tail<3>() = cross(V.head<3>(), M.tail<3>()) + cross(V.tail<3>(), M.head<3>());
  return r;
}

// Force cross product V ×* F.
EIGEN_ALWAYS_INLINE Vector6d forceCross(const Vector6d& V, const Vector6d& F) {
  Vector6d r;
  r.head<3>() = cross(V.head<3>(), F.head<3>()) + cross(V.tail<3>(), F.tail<3>());
  r.tail<3>() = cross(V.head<3>(), F.tail<3>());
  return r;
}

// A force f with moment n about point P (world) as a spatial force about O.
inline Vector6d spatialForceAt(const Eigen::Vector3d& point, const Eigen::Vector3d& moment,
                               const Eigen::Vector3d& force) {
  Vector6d F;
  F << moment + point.cross(force), force;
  return F;
}

// Velocity [ω; v_P] of the body point P from its spatial velocity V (v_P = v_O + ω × P).
inline Vector6d velocityAtPoint(const Vector6d& V, const Eigen::Vector3d& point) {
  Vector6d r;
  r << V.head<3>(), V.tail<3>() + V.head<3>().cross(point);
  return r;
}

}  // namespace mechsim::core
