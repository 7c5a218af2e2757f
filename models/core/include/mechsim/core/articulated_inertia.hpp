#pragma once
// Articulated-body inertia (Featherstone, RBDA §7.1): a symmetric 6×6 [[A, B], [Bᵀ, C]] in one body's
// coordinates, kept as its three 3×3 blocks (A, C symmetric) so that ABA's updates and frame
// changes work on 3×3 matrices. Unlike a rigid-body inertia it has no 10-parameter form.
#include <Eigen/Core>

#include "mechsim/core/spatial_inertia.hpp"
#include "mechsim/core/spatial_transform.hpp"

namespace mechsim::core {

// [r] M, column by column.
EIGEN_ALWAYS_INLINE Eigen::Matrix3d crossColumns(const Eigen::Vector3d& r, const Eigen::Matrix3d& M) {
  Eigen::Matrix3d out;
  for (int c = 0; c < 3; ++c) out.col(c) = cross(r, M.col(c));
  return out;
}

struct ArticulatedInertia {
  Eigen::Matrix3d A, B, C;

  static ArticulatedInertia of(const SpatialInertia& I) {
    ArticulatedInertia a;
    a.A = I.I;
    a.B << 0.0, -I.h.z(), I.h.y(), I.h.z(), 0.0, -I.h.x(), -I.h.y(), I.h.x(), 0.0;
    a.C = I.m * Eigen::Matrix3d::Identity();
    return a;
  }

  EIGEN_ALWAYS_INLINE Vector6d operator*(const Vector6d& v) const {
    const Eigen::Vector3d w = v.head<3>(), u = v.tail<3>();
    const Eigen::Vector3d n = A * w + B * u, f = B.transpose() * w + C * u;
    Vector6d out;
    out.head<3>() = n;
    out.tail<3>() = f;
    return out;
  }
  // I [a; 0] for an axis a (the U = IA S of a revolute joint); for a = e_k, the k-th column.
  EIGEN_ALWAYS_INLINE Vector6d timesAngular(const Eigen::Vector3d& a) const {
    const Eigen::Vector3d n = A * a, f = B.transpose() * a;
    Vector6d out;
    out.head<3>() = n;
    out.tail<3>() = f;
    return out;
  }
  template <int Axis>
  EIGEN_ALWAYS_INLINE Vector6d column() const {
    Vector6d out;
    out.head<3>() = A.col(Axis);
    out.tail<3>() = B.row(Axis).transpose();
    return out;
  }
  // I − w U Uᵀ (the part of I that a joint with U = IA S and w = 1/(Sᵀ U) passes on).
  EIGEN_ALWAYS_INLINE void subtractOuter(const Vector6d& U, double w) {
    const Eigen::Vector3d wa = w * U.head<3>();
    A.noalias() -= wa * U.head<3>().transpose();
    B.noalias() -= wa * U.tail<3>().transpose();
    C.noalias() -= (w * U.tail<3>()) * U.tail<3>().transpose();
  }
  EIGEN_ALWAYS_INLINE ArticulatedInertia& operator+=(const ArticulatedInertia& o) {
    A += o.A;
    B += o.B;
    C += o.C;
    return *this;
  }
  // Xᵀ I X: this inertia (B coordinates) in A coordinates, X = ^B X_A. With the rotated blocks
  // A' = Eᵀ A E, …: [A' + [r] B'ᵀ − B'' [r], B''; B''ᵀ, C'] where B'' = B' + [r] C'. Since
  // M [r] = −([r] Mᵀ)ᵀ, the top-left block is A' + K + Kᵀ + [r] ([r] C')ᵀ with K = [r] B'ᵀ.
  template <int Axis = -1>
  EIGEN_ALWAYS_INLINE ArticulatedInertia transposeTransformed(const SpatialTransform& X) const {
    ArticulatedInertia out;
    out.C = X.rotateBack<Axis>(C);
    const Eigen::Matrix3d Br = X.rotateBack<Axis>(B);
    const Eigen::Matrix3d rC = crossColumns(X.r, out.C);
    out.B = Br + rC;
    const Eigen::Matrix3d K = crossColumns(X.r, Br.transpose());
    out.A = X.rotateBack<Axis>(A) + K + K.transpose() + crossColumns(X.r, rC.transpose());
    return out;
  }
  Matrix6d matrix() const {
    Matrix6d M;
    M << A, B, B.transpose(), C;
    return M;
  }
};

}  // namespace mechsim::core
