#pragma once
// Rigid-body spatial inertia in its 10 parameters (Featherstone, RBDA §2.13): mass m, first moment
// h = m c and rotational inertia Ī about the frame origin, all in one body's coordinates. As a 6×6
// matrix [[Ī, [h]], [[h]ᵀ, m 1]]. Sums and frame changes keep this form, so composite inertias
// (CRBA) never need the 6×6 matrix.
#include <Eigen/Core>

#include "mechsim/core/spatial_transform.hpp"

namespace mechsim::core {

struct SpatialInertia {
  double m = 0.0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();

  // From mass, CoM and the inertia about the CoM (same axes): Ī = I_G + m ([c]ᵀ[c]) (parallel axes).
  static SpatialInertia fromCom(double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertiaG) {
    SpatialInertia s;
    s.m = mass;
    s.h = mass * com;
    s.I = inertiaG + mass * (com.squaredNorm() * Eigen::Matrix3d::Identity() - com * com.transpose());
    return s;
  }

  // I v = [Ī ω + h × v; m v − h × ω].
  EIGEN_ALWAYS_INLINE Vector6d operator*(const Vector6d& v) const {
    Vector6d f;
    f.head<3>().noalias() = I * v.head<3>();
    f.head<3>() += cross(h, v.tail<3>());
    f.tail<3>() = m * v.tail<3>() - cross(h, v.head<3>());
    return f;
  }

  SpatialInertia& operator+=(const SpatialInertia& o) {
    m += o.m;
    h += o.h;
    I += o.I;
    return *this;
  }

  // Xᵀ I X: this inertia (in B coordinates) in A coordinates, X = ^B X_A (RBDA Table 2.5). With
  // h' = Eᵀ h and h'' = h' + m r: Ī'' = Eᵀ Ī E − [r][h'] − [h''][r].
  template <int Axis = -1>
  EIGEN_ALWAYS_INLINE SpatialInertia transposeTransformed(const SpatialTransform& X) const {
    SpatialInertia s;
    s.m = m;
    const Eigen::Vector3d hr = X.rotateBack<Axis>(h);
    s.h = hr + m * X.r;
    // [a][b] = b aᵀ − (a·b) 1.
    s.I = X.rotateBack<Axis>(I);
    s.I -= hr * X.r.transpose() + X.r * s.h.transpose();
    s.I.diagonal().array() += X.r.dot(hr) + X.r.dot(s.h);
    return s;
  }

  Matrix6d matrix() const {
    Matrix6d M;
    Eigen::Matrix3d hx;
    hx << 0.0, -h.z(), h.y(), h.z(), 0.0, -h.x(), -h.y(), h.x(), 0.0;
    M << I, hx, hx.transpose(), m * Eigen::Matrix3d::Identity();
    return M;
  }
};

}  // namespace mechsim::core
