// Rotations against independent constructions: Eigen's AngleAxis, a hand-written Hamilton product,
// orthogonality and determinant, round trips, and gimbal lock reported as SingularityError.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mechsim/core/error.hpp"
#include "mechsim/core/rotations.hpp"

namespace mechsim::core {
namespace {

using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::Vector4d;

constexpr double kPi = 3.14159265358979323846;
// A product of three rotations, each entry a sum of a few products of sines and cosines: a few ulp.
constexpr double kMatrixTolerance = 1e-14;

// Angles that avoid the lock (β ∈ (0, π)) and cover all quadrants of α and γ.
std::vector<Vector3d> sampleAngles() {
  std::vector<Vector3d> samples;
  for (double alpha : {-3.0, -1.2, 0.0, 0.4, 2.9})
    for (double beta : {0.1, 0.7, 1.5, 2.4, 3.0})
      for (double gamma : {-2.5, -0.3, 0.0, 1.1, 3.1}) samples.emplace_back(alpha, beta, gamma);
  return samples;
}

// Hamilton product of scalar-first quaternions, written out (independent of Eigen's operator*).
Vector4d hamilton(const Vector4d& p, const Vector4d& q) {
  return {p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3],
          p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2],
          p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1],
          p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0]};
}

Vector4d elementaryQuaternion(double angle, int axis) {
  Vector4d q = Vector4d::Zero();
  q[0] = std::cos(angle / 2);
  q[1 + axis] = std::sin(angle / 2);
  return q;
}

TEST(Rotations, ElementaryMatricesMatchAngleAxis) {
  for (double a : {-2.7, -0.5, 0.0, 0.3, 1.9, kPi}) {
    EXPECT_TRUE(Rx(a).isApprox(AngleAxisd(a, Vector3d::UnitX()).toRotationMatrix(), kMatrixTolerance)) << a;
    EXPECT_TRUE(Ry(a).isApprox(AngleAxisd(a, Vector3d::UnitY()).toRotationMatrix(), kMatrixTolerance)) << a;
    EXPECT_TRUE(Rz(a).isApprox(AngleAxisd(a, Vector3d::UnitZ()).toRotationMatrix(), kMatrixTolerance)) << a;
  }
}

TEST(Rotations, SkewIsTheCrossProduct) {
  const Vector3d a(0.3, -1.2, 2.5), b(-0.7, 0.4, 1.1);
  // Each entry is a single product difference: exact to one rounding.
  EXPECT_LT((skew(a) * b - a.cross(b)).norm(), 1e-15);
  EXPECT_EQ((skew(a) + skew(a).transpose()).cwiseAbs().maxCoeff(), 0.0);  // antisymmetric, exactly
}

TEST(Rotations, ZyzMatrixIsTheProductOfAngleAxisRotationsAndIsProper) {
  for (const Vector3d& zyz : sampleAngles()) {
    const Matrix3d R = zyzToMatrix(zyz);
    const Matrix3d expected = (AngleAxisd(zyz[0], Vector3d::UnitZ()) * AngleAxisd(zyz[1], Vector3d::UnitY()) *
                               AngleAxisd(zyz[2], Vector3d::UnitZ()))
                                  .toRotationMatrix();
    EXPECT_LT((R - expected).cwiseAbs().maxCoeff(), kMatrixTolerance) << zyz.transpose();
    EXPECT_LT((R.transpose() * R - Matrix3d::Identity()).cwiseAbs().maxCoeff(), kMatrixTolerance);
    EXPECT_NEAR(R.determinant(), 1.0, kMatrixTolerance);
  }
}

TEST(Rotations, MatrixToZyzRoundTrip) {
  for (const Vector3d& zyz : sampleAngles()) {
    // atan2 of entries exact to a few ulp; α and γ lose a factor 1/sin β (β = 3.0: ~7): 1e-13.
    EXPECT_LT((matrixToZyz(zyzToMatrix(zyz)) - zyz).cwiseAbs().maxCoeff(), 1e-13) << zyz.transpose();
  }
}

TEST(Rotations, ZyzQuaternionIsTheHamiltonProductOfElementaryQuaternions) {
  for (const Vector3d& zyz : sampleAngles()) {
    const Vector4d expected = hamilton(hamilton(elementaryQuaternion(zyz[0], 2), elementaryQuaternion(zyz[1], 1)),
                                       elementaryQuaternion(zyz[2], 2));
    const Eigen::Quaterniond q = zyzToQuaternion(zyz);
    EXPECT_LT((toWxyz(q) - expected).cwiseAbs().maxCoeff(), kMatrixTolerance) << zyz.transpose();
    EXPECT_NEAR(q.norm(), 1.0, kMatrixTolerance);
    EXPECT_LT((q.toRotationMatrix() - zyzToMatrix(zyz)).cwiseAbs().maxCoeff(), kMatrixTolerance);
  }
}

TEST(Rotations, QuaternionToZyzRoundTripIgnoresSignAndScale) {
  for (const Vector3d& zyz : sampleAngles()) {
    const Eigen::Quaterniond q = zyzToQuaternion(zyz);
    const Eigen::Quaterniond minusQ(-q.w(), -q.x(), -q.y(), -q.z());
    const Eigen::Quaterniond scaled(2.0 * q.w(), 2.0 * q.x(), 2.0 * q.y(), 2.0 * q.z());
    // As the matrix round trip, plus the rounding of the quaternion → matrix step.
    for (const auto& variant : {q, minusQ, scaled})
      EXPECT_LT((quaternionToZyz(variant) - zyz).cwiseAbs().maxCoeff(), 1e-13) << zyz.transpose();
  }
}

TEST(Rotations, WxyzArraysAreScalarFirst) {
  const Eigen::Quaterniond q(AngleAxisd(0.8, Vector3d(1, 2, 2).normalized()));
  const Vector4d wxyz = toWxyz(q);
  // Exact: the functions only copy coefficients.
  EXPECT_EQ(wxyz[0], std::cos(0.4));
  EXPECT_EQ(wxyz[1], q.x());
  EXPECT_EQ(wxyz[2], q.y());
  EXPECT_EQ(wxyz[3], q.z());
  EXPECT_EQ(toWxyz(fromWxyz(wxyz)), wxyz);
}

TEST(Rotations, GimbalLockIsReportedAsSingularity) {
  for (double beta : {0.0, kPi, 1e-12, kPi - 1e-12}) {
    const Vector3d zyz(0.3, beta, -0.4);
    EXPECT_THROW(matrixToZyz(zyzToMatrix(zyz)), SingularityError) << beta;
    EXPECT_THROW(quaternionToZyz(zyzToQuaternion(zyz)), SingularityError) << beta;
  }
  try {
    matrixToZyz(Matrix3d::Identity());
    FAIL() << "identity is a lock configuration";
  } catch (const SingularityError& e) {
    EXPECT_NE(std::string(e.what()).find("gimbal lock"), std::string::npos) << e.what();
  }
  // Just outside the lock tolerance the angles are separable again; the error bound for α and γ is
  // then eps / sin β ≈ 2e-10.
  const Vector3d nearLock(0.3, 1e-6, -0.4);
  EXPECT_LT((matrixToZyz(zyzToMatrix(nearLock)) - nearLock).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace mechsim::core
