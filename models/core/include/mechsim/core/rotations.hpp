#pragma once
// Rotations: elementary matrices, Z-Y-Z Euler angles, unit quaternions (scalar-first w,x,y,z in
// every array; Eigen::Quaterniond is used in code) and the maps between Z-Y-Z angle rates and the
// angular velocity expressed in the fixed (world) frame.
//
// Z-Y-Z convention: R(α, β, γ) = Rz(α) Ry(β) Rz(γ), rotations about the moving axes.
// Gimbal lock is sin β = 0: angles ↔ angular velocity is then not invertible; such input is reported
// with a SingularityError instead of dividing by zero.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mechsim::core {

Eigen::Matrix3d Rx(double angle);
Eigen::Matrix3d Ry(double angle);
Eigen::Matrix3d Rz(double angle);
// Skew-symmetric cross-product matrix: skew(a) b = a × b.
Eigen::Matrix3d skew(const Eigen::Vector3d& a);

// Z-Y-Z angles (α, β, γ) ↔ rotation matrix. matrixToZyz returns β ∈ [0, π] and throws
// SingularityError when sin β < lockTolerance (α and γ are then not separable).
Eigen::Matrix3d zyzToMatrix(const Eigen::Vector3d& zyz);
Eigen::Vector3d matrixToZyz(const Eigen::Matrix3d& R, double lockTolerance = 1e-9);

Eigen::Quaterniond zyzToQuaternion(const Eigen::Vector3d& zyz);
Eigen::Vector3d quaternionToZyz(const Eigen::Quaterniond& q, double lockTolerance = 1e-9);
// Scalar-first array [w, x, y, z] ↔ Eigen quaternion.
Eigen::Vector4d toWxyz(const Eigen::Quaterniond& q);
Eigen::Quaterniond fromWxyz(const Eigen::Vector4d& wxyz);

// ω = E(α, β) φ̇ with φ = (α, β, γ); E's columns are the world-frame axes of the three rotations.
Eigen::Matrix3d zyzRateMatrix(const Eigen::Vector3d& zyz);
Eigen::Vector3d zyzRatesToAngularVelocity(const Eigen::Vector3d& zyz, const Eigen::Vector3d& zyzRates);
// ω̇ = E φ̈ + Ė φ̇.
Eigen::Vector3d zyzToAngularAcceleration(const Eigen::Vector3d& zyz, const Eigen::Vector3d& zyzRates,
                                         const Eigen::Vector3d& zyzAccelerations);
// Inverses; throw SingularityError at gimbal lock (|sin β| < lockTolerance).
Eigen::Vector3d angularVelocityToZyzRates(const Eigen::Vector3d& zyz, const Eigen::Vector3d& omega,
                                          double lockTolerance = 1e-9);
Eigen::Vector3d angularAccelerationToZyzAccelerations(const Eigen::Vector3d& zyz,
                                                      const Eigen::Vector3d& zyzRates,
                                                      const Eigen::Vector3d& omegaDot,
                                                      double lockTolerance = 1e-9);

// Quaternion kinematics: q̇ = ½ G(q) ω with ω in the world frame (scalar-first arrays).
Eigen::Matrix<double, 4, 3> quaternionRateMatrixWorld(const Eigen::Vector4d& wxyz);
// ... and with ω in the body frame.
Eigen::Matrix<double, 4, 3> quaternionRateMatrixBody(const Eigen::Vector4d& wxyz);

}  // namespace mechsim::core
