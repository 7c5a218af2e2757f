#pragma once
// Plücker transform between body frames (Featherstone, RBDA §2.8), kept as the pair (E, r) instead
// of a 6×6 matrix: frame B has orientation E (coordinates in A → coordinates in B) and origin r
// (in A coordinates). Spatial vectors are [angular; linear], as in spatial.hpp, but each in the
// coordinates of its own body and about its origin. The body-frame algorithms (rnea, crba, aba) use
// only these products, which cost a fraction of the 6×6 ones.
#include <Eigen/Core>

#include "mechsim/core/spatial.hpp"

namespace mechsim::core {

struct SpatialTransform {
  Eigen::Matrix3d E = Eigen::Matrix3d::Identity();
  Eigen::Vector3d r = Eigen::Vector3d::Zero();

  // ^B X_A m: a motion vector from A to B coordinates, [E ω; E (v − r × ω)].
  Vector6d applyMotion(const Vector6d& m) const {
    Vector6d out;
    out.head<3>().noalias() = E * m.head<3>();
    out.tail<3>().noalias() = E * (m.tail<3>() - r.cross(m.head<3>()));
    return out;
  }
  // ^B X_A* f: a force from A to B coordinates, [E (n − r × f); E f].
  Vector6d applyForce(const Vector6d& f) const {
    Vector6d out;
    out.head<3>().noalias() = E * (f.head<3>() - r.cross(f.tail<3>()));
    out.tail<3>().noalias() = E * f.tail<3>();
    return out;
  }
  // ^A X_B* f = (^B X_A)ᵀ f: a force from B back to A coordinates, [Eᵀ n + r × Eᵀ f; Eᵀ f].
  Vector6d applyTransposeForce(const Vector6d& f) const {
    Vector6d out;
    out.tail<3>().noalias() = E.transpose() * f.tail<3>();
    out.head<3>().noalias() = E.transpose() * f.head<3>();
    out.head<3>() += r.cross(out.tail<3>());
    return out;
  }
};

// Xᵀ I X for a symmetric 6×6 inertia I in B coordinates (articulated-body inertias, which have no
// rigid-body form): the same inertia in A coordinates. Blockwise with I = [A B; Bᵀ C] and the
// rotated blocks A' = Eᵀ A E, …: [A' + [r] B'ᵀ − B'' [r], B''; B''ᵀ, C'] with B'' = B' + [r] C'.
inline Matrix6d transposeTransformInertia(const SpatialTransform& X, const Matrix6d& I) {
  const Eigen::Matrix3d A = X.E.transpose() * I.topLeftCorner<3, 3>() * X.E;
  const Eigen::Matrix3d B = X.E.transpose() * I.topRightCorner<3, 3>() * X.E;
  const Eigen::Matrix3d C = X.E.transpose() * I.bottomRightCorner<3, 3>() * X.E;
  Eigen::Matrix3d rx;  // [r], inline here: this runs once per body and call
  rx << 0.0, -X.r.z(), X.r.y(), X.r.z(), 0.0, -X.r.x(), -X.r.y(), X.r.x(), 0.0;
  Matrix6d out;
  out.topRightCorner<3, 3>() = B + rx * C;
  out.topLeftCorner<3, 3>() = A + rx * B.transpose() - out.topRightCorner<3, 3>() * rx;
  out.bottomLeftCorner<3, 3>() = out.topRightCorner<3, 3>().transpose();
  out.bottomRightCorner<3, 3>() = C;
  return out;
}

}  // namespace mechsim::core
