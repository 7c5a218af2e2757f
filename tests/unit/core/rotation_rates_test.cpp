// Z-Y-Z rate maps and quaternion rate matrices against central differences of R(t) and q(t) along a
// smooth angle path: ω is read from Ṙ Rᵀ = skew(ω), ω̇ from the difference of ω(t).
#include <gtest/gtest.h>

#include <cmath>

#include "mechsim/core/error.hpp"
#include "mechsim/core/rotations.hpp"
#include "mechsim/test/finite_difference.hpp"

namespace mechsim::core {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

// h = 1e-5 s: truncation h²/6 |f'''| ≈ 1e-10 and rounding eps/h ≈ 1e-11 for these O(1..10) paths,
// so 1e-8 leaves margin while an error in any term of the maps (O(0.1) or more) cannot pass.
constexpr double kStep = 1e-5;
constexpr double kFdTolerance = 1e-8;

// φ(t) = (α, β, γ) with every rate and acceleration non-zero and β well away from the lock.
struct AnglePath {
  Vector3d angles(double t) const { return {0.3 + 0.8 * t - 0.2 * t * t, 1.1 + 0.5 * std::sin(1.3 * t), -0.6 + 1.7 * t}; }
  Vector3d rates(double t) const { return {0.8 - 0.4 * t, 0.65 * std::cos(1.3 * t), 1.7}; }
  Vector3d accelerations(double t) const { return {-0.4, -0.845 * std::sin(1.3 * t), 0.0}; }
};

Vector3d angularVelocityFromRotationRate(const AnglePath& path, double t) {
  const Matrix3d Rdot = (zyzToMatrix(path.angles(t + kStep)) - zyzToMatrix(path.angles(t - kStep))) / (2 * kStep);
  const Matrix3d W = Rdot * zyzToMatrix(path.angles(t)).transpose();  // = skew(ω)
  return {W(2, 1), W(0, 2), W(1, 0)};
}

TEST(RotationRates, AngularVelocityMatchesRotationMatrixRate) {
  const AnglePath path;
  for (double t : {0.0, 0.4, 1.3, 2.2}) {
    const Vector3d omega = zyzRatesToAngularVelocity(path.angles(t), path.rates(t));
    EXPECT_LT((omega - angularVelocityFromRotationRate(path, t)).cwiseAbs().maxCoeff(), kFdTolerance) << t;
  }
}

TEST(RotationRates, AngularAccelerationMatchesDifferenceOfAngularVelocity) {
  const AnglePath path;
  const auto omega = [&](double t) -> VectorXd { return zyzRatesToAngularVelocity(path.angles(t), path.rates(t)); };
  for (double t : {0.0, 0.4, 1.3, 2.2}) {
    const Vector3d omegaDot = zyzToAngularAcceleration(path.angles(t), path.rates(t), path.accelerations(t));
    EXPECT_LT((omegaDot - Vector3d(test::centralDifference(omega, t, kStep))).cwiseAbs().maxCoeff(), kFdTolerance)
        << t;
  }
}

TEST(RotationRates, InverseMapsRoundTrip) {
  const AnglePath path;
  for (double t : {0.0, 0.4, 1.3, 2.2}) {
    const Vector3d zyz = path.angles(t), rates = path.rates(t), acc = path.accelerations(t);
    // A 3×3 closed-form inverse with 1/sin β ≤ 2 here: a few ulp of the O(1) inputs.
    const Vector3d omega = zyzRatesToAngularVelocity(zyz, rates);
    EXPECT_LT((angularVelocityToZyzRates(zyz, omega) - rates).cwiseAbs().maxCoeff(), 1e-14) << t;
    const Vector3d omegaDot = zyzToAngularAcceleration(zyz, rates, acc);
    EXPECT_LT((angularAccelerationToZyzAccelerations(zyz, rates, omegaDot) - acc).cwiseAbs().maxCoeff(), 1e-14)
        << t;
  }
}

TEST(RotationRates, InverseMapsReportGimbalLock) {
  const Vector3d omega(0.1, 0.2, 0.3);
  for (double beta : {0.0, 3.14159265358979323846}) {
    const Vector3d zyz(0.4, beta, 0.2);
    EXPECT_THROW(angularVelocityToZyzRates(zyz, omega), SingularityError) << beta;
    EXPECT_THROW(angularAccelerationToZyzAccelerations(zyz, omega, omega), SingularityError) << beta;
  }
  // The forward maps are defined everywhere (a trajectory may start at β = 0).
  EXPECT_TRUE(zyzRatesToAngularVelocity(Vector3d::Zero(), omega).allFinite());
  EXPECT_TRUE(zyzToAngularAcceleration(Vector3d::Zero(), omega, omega).allFinite());
}

TEST(RotationRates, QuaternionRateMatricesMatchQuaternionRate) {
  const AnglePath path;
  // zyzToQuaternion is a product of half-angle quaternions, continuous in t (no sign flips).
  const auto quaternion = [&](double t) -> VectorXd { return toWxyz(zyzToQuaternion(path.angles(t))); };
  for (double t : {0.0, 0.4, 1.3, 2.2}) {
    const Eigen::Vector4d q = quaternion(t);
    const Vector3d omega = zyzRatesToAngularVelocity(path.angles(t), path.rates(t));
    const Vector3d omegaBody = zyzToMatrix(path.angles(t)).transpose() * omega;
    const VectorXd qdot = test::centralDifference(quaternion, t, kStep);
    EXPECT_LT((0.5 * quaternionRateMatrixWorld(q) * omega - qdot).cwiseAbs().maxCoeff(), kFdTolerance) << t;
    EXPECT_LT((0.5 * quaternionRateMatrixBody(q) * omegaBody - qdot).cwiseAbs().maxCoeff(), kFdTolerance) << t;
  }
}

}  // namespace
}  // namespace mechsim::core
