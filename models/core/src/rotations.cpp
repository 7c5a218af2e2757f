#include "mechsim/core/rotations.hpp"

#include <cmath>
#include <sstream>

#include "mechsim/core/error.hpp"

namespace mechsim::core {

Eigen::Matrix3d Rx(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, c, -s, 0, s, c;
  return R;
}

Eigen::Matrix3d Ry(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}

Eigen::Matrix3d Rz(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

Eigen::Matrix3d zyzToMatrix(const Eigen::Vector3d& zyz) { return Rz(zyz[0]) * Ry(zyz[1]) * Rz(zyz[2]); }

namespace {

void requireNoGimbalLock(double sinBeta, double tolerance, const char* what) {
  if (std::abs(sinBeta) < tolerance) {
    std::ostringstream os;
    os << what << ": Z-Y-Z gimbal lock (sin beta = " << sinBeta
       << "); alpha and gamma are not separable there";
    throw SingularityError(os.str());
  }
}

}  // namespace

Eigen::Vector3d matrixToZyz(const Eigen::Matrix3d& R, double lockTolerance) {
  // R = [.. .. cα sβ; .. .. sα sβ; -sβ cγ, sβ sγ, cβ]
  const double sinBeta = std::hypot(R(0, 2), R(1, 2));
  requireNoGimbalLock(sinBeta, lockTolerance, "matrixToZyz");
  return {std::atan2(R(1, 2), R(0, 2)), std::atan2(sinBeta, R(2, 2)), std::atan2(R(2, 1), -R(2, 0))};
}

Eigen::Quaterniond zyzToQuaternion(const Eigen::Vector3d& zyz) {
  using Eigen::AngleAxisd;
  return Eigen::Quaterniond(AngleAxisd(zyz[0], Eigen::Vector3d::UnitZ()) *
                            AngleAxisd(zyz[1], Eigen::Vector3d::UnitY()) *
                            AngleAxisd(zyz[2], Eigen::Vector3d::UnitZ()));
}

Eigen::Vector3d quaternionToZyz(const Eigen::Quaterniond& q, double lockTolerance) {
  return matrixToZyz(q.normalized().toRotationMatrix(), lockTolerance);
}

Eigen::Vector4d toWxyz(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

Eigen::Quaterniond fromWxyz(const Eigen::Vector4d& wxyz) {
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}

Eigen::Matrix3d zyzRateMatrix(const Eigen::Vector3d& zyz) {
  const double ca = std::cos(zyz[0]), sa = std::sin(zyz[0]);
  const double cb = std::cos(zyz[1]), sb = std::sin(zyz[1]);
  Eigen::Matrix3d E;
  // columns: e_z, Rz(α) e_y, Rz(α) Ry(β) e_z
  E << 0, -sa, ca * sb,  //
      0, ca, sa * sb,    //
      1, 0, cb;
  return E;
}

Eigen::Vector3d zyzRatesToAngularVelocity(const Eigen::Vector3d& zyz, const Eigen::Vector3d& rates) {
  return zyzRateMatrix(zyz) * rates;
}

namespace {

// Ė for φ̇ = (α̇, β̇, γ̇).
Eigen::Matrix3d zyzRateMatrixDerivative(const Eigen::Vector3d& zyz, const Eigen::Vector3d& rates) {
  const double ca = std::cos(zyz[0]), sa = std::sin(zyz[0]);
  const double cb = std::cos(zyz[1]), sb = std::sin(zyz[1]);
  const double da = rates[0], db = rates[1];
  Eigen::Matrix3d Ed;
  Ed << 0, -ca * da, -sa * sb * da + ca * cb * db,  //
      0, -sa * da, ca * sb * da + sa * cb * db,     //
      0, 0, -sb * db;
  return Ed;
}

}  // namespace

Eigen::Vector3d zyzToAngularAcceleration(const Eigen::Vector3d& zyz, const Eigen::Vector3d& rates,
                                         const Eigen::Vector3d& accelerations) {
  return zyzRateMatrix(zyz) * accelerations + zyzRateMatrixDerivative(zyz, rates) * rates;
}

namespace {

// E⁻¹ in closed form (det E = -sin β).
Eigen::Matrix3d zyzRateMatrixInverse(const Eigen::Vector3d& zyz, double lockTolerance, const char* what) {
  const double ca = std::cos(zyz[0]), sa = std::sin(zyz[0]);
  const double cb = std::cos(zyz[1]), sb = std::sin(zyz[1]);
  requireNoGimbalLock(sb, lockTolerance, what);
  Eigen::Matrix3d Ei;
  Ei << -ca * cb / sb, -sa * cb / sb, 1,  //
      -sa, ca, 0,                         //
      ca / sb, sa / sb, 0;
  return Ei;
}

}  // namespace

Eigen::Vector3d angularVelocityToZyzRates(const Eigen::Vector3d& zyz, const Eigen::Vector3d& omega,
                                          double lockTolerance) {
  return zyzRateMatrixInverse(zyz, lockTolerance, "angularVelocityToZyzRates") * omega;
}

Eigen::Vector3d angularAccelerationToZyzAccelerations(const Eigen::Vector3d& zyz,
                                                      const Eigen::Vector3d& rates,
                                                      const Eigen::Vector3d& omegaDot,
                                                      double lockTolerance) {
  return zyzRateMatrixInverse(zyz, lockTolerance, "angularAccelerationToZyzAccelerations") *
         (omegaDot - zyzRateMatrixDerivative(zyz, rates) * rates);
}

Eigen::Matrix<double, 4, 3> quaternionRateMatrixWorld(const Eigen::Vector4d& q) {
  // q̇ = ½ [0; ω] ⊗ q
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  Eigen::Matrix<double, 4, 3> G;
  G << -x, -y, -z,  //
      w, z, -y,     //
      -z, w, x,     //
      y, -x, w;
  return G;
}

Eigen::Matrix<double, 4, 3> quaternionRateMatrixBody(const Eigen::Vector4d& q) {
  // q̇ = ½ q ⊗ [0; ω_body]
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  Eigen::Matrix<double, 4, 3> G;
  G << -x, -y, -z,  //
      w, -z, y,     //
      z, w, -x,     //
      -y, x, w;
  return G;
}

}  // namespace mechsim::core
