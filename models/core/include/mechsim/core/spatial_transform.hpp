#pragma once
// Plücker transform between body frames (Featherstone, RBDA §2.8), kept as the pair (E, r) instead
// of a 6×6 matrix: frame B has orientation E (coordinates in A → coordinates in B) and origin r
// (in A coordinates). Spatial vectors are [angular; linear], as in spatial.hpp, but each in the
// coordinates of its own body and about its origin. The body-frame algorithms (rnea, crba, aba) use
// only these products, which cost a fraction of the 6×6 ones.
//
// Most joints rotate about a coordinate axis of their parent's frame; then E is the identity but
// for the 2×2 block [c s; −s c] in rows and columns (i, j) = (axis + 1, axis + 2) mod 3, and the
// products below, compiled for that axis (template argument Axis; −1: any E), touch only those
// entries (a third of the work of a full 3×3 product). withAxis picks the instance for X.axis.
#include <type_traits>

#include <Eigen/Core>

#include "mechsim/core/spatial.hpp"

namespace mechsim::core {

struct SpatialTransform {
  Eigen::Matrix3d E = Eigen::Matrix3d::Identity();
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  int axis = -1;  // 0, 1, 2: E is a rotation about that coordinate axis; −1: any rotation

  // E x and Eᵀ x.
  template <int Axis = -1>
  EIGEN_ALWAYS_INLINE Eigen::Vector3d rotate(const Eigen::Vector3d& x) const {
    if constexpr (Axis < 0) {
      return E * x;
    } else {
      constexpr int i = (Axis + 1) % 3, j = (Axis + 2) % 3;
      const double c = E(i, i), s = E(i, j);
      Eigen::Vector3d y;
      y[Axis] = x[Axis];
      y[i] = c * x[i] + s * x[j];
      y[j] = c * x[j] - s * x[i];
      return y;
    }
  }
  template <int Axis = -1>
  EIGEN_ALWAYS_INLINE Eigen::Vector3d rotateBack(const Eigen::Vector3d& x) const {
    if constexpr (Axis < 0) {
      return E.transpose() * x;
    } else {
      constexpr int i = (Axis + 1) % 3, j = (Axis + 2) % 3;
      const double c = E(i, i), s = E(i, j);
      Eigen::Vector3d y;
      y[Axis] = x[Axis];
      y[i] = c * x[i] - s * x[j];
      y[j] = c * x[j] + s * x[i];
      return y;
    }
  }
  // Eᵀ A E: a 3×3 block of an inertia (B coordinates) in A coordinates.
  template <int Axis = -1>
  EIGEN_ALWAYS_INLINE Eigen::Matrix3d rotateBack(const Eigen::Matrix3d& A) const {
    if constexpr (Axis < 0) {
      return E.transpose() * A * E;
    } else {
      constexpr int i = (Axis + 1) % 3, j = (Axis + 2) % 3;
      const double c = E(i, i), s = E(i, j);
      Eigen::Matrix3d B;
      B.col(Axis) = A.col(Axis);
      B.col(i) = c * A.col(i) - s * A.col(j);
      B.col(j) = s * A.col(i) + c * A.col(j);
      Eigen::Matrix3d C;
      C.row(Axis) = B.row(Axis);
      C.row(i) = c * B.row(i) - s * B.row(j);
      C.row(j) = s * B.row(i) + c * B.row(j);
      return C;
    }
  }
  // R Eᵀ: the orientation (B → world) of frame B from that of A.
  template <int Axis = -1>
  EIGEN_ALWAYS_INLINE Eigen::Matrix3d orientation(const Eigen::Matrix3d& R) const {
    if constexpr (Axis < 0) {
      return R * E.transpose();
    } else {
      constexpr int i = (Axis + 1) % 3, j = (Axis + 2) % 3;
      const double c = E(i, i), s = E(i, j);
      Eigen::Matrix3d out;
      out.col(Axis) = R.col(Axis);
      out.col(i) = c * R.col(i) + s * R.col(j);
      out.col(j) = c * R.col(j) - s * R.col(i);
      return out;
    }
  }

  // ^B X_A m: a motion vector from A to B coordinates, [E ω; E (v − r × ω)].
  template <int Axis = -1>
  EIGEN_ALWAYS_INLINE Vector6d applyMotion(const Vector6d& m) const {
    Vector6d out;
    out.head<3>() = rotate<Axis>(m.head<3>());
    out.tail<3>() = rotate<Axis>(m.tail<3>() - cross(r, m.head<3>()));
    return out;
  }
  // ^B X_A* f: a force from A to B coordinates, [E (n − r × f); E f].
  template <int Axis = -1>
  EIGEN_ALWAYS_INLINE Vector6d applyForce(const Vector6d& f) const {
    Vector6d out;
    out.head<3>() = rotate<Axis>(f.head<3>() - cross(r, f.tail<3>()));
    out.tail<3>() = rotate<Axis>(f.tail<3>());
    return out;
  }
  // ^A X_B* f = (^B X_A)ᵀ f: a force from B back to A coordinates, [Eᵀ n + r × Eᵀ f; Eᵀ f].
  template <int Axis = -1>
  EIGEN_ALWAYS_INLINE Vector6d applyTransposeForce(const Vector6d& f) const {
    const Eigen::Vector3d force = rotateBack<Axis>(Eigen::Vector3d(f.tail<3>()));
    Vector6d out;
    out.head<3>() = rotateBack<Axis>(Eigen::Vector3d(f.head<3>())) + cross(r, force);
    out.tail<3>() = force;
    return out;
  }
};

template <int Axis>
using AxisTag = std::integral_constant<int, Axis>;

// f(AxisTag<axis>{}) for axis 0, 1, 2, otherwise f(AxisTag<-1>{}): the caller's products compiled
// for X.axis (read it as decltype(tag)::value).
template <class F>
decltype(auto) withAxis(int axis, F&& f) {
  switch (axis) {
    case 0: return f(AxisTag<0>{});
    case 1: return f(AxisTag<1>{});
    case 2: return f(AxisTag<2>{});
    default: return f(AxisTag<-1>{});
  }
}

}  // namespace mechsim::core
