// Chain forward kinematics, Jacobian and rate recursion of the rrrur3 model (rrrur3.md §3, §5.3, §7.1;
// tests V1, V2, V7).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "mechsim/test/finite_difference.hpp"
#include "rrrur3_test_util.hpp"

namespace mechsim::rrrur3 {
namespace {

using Matrix4d = Eigen::Matrix4d;

// The thesis's elementary homogeneous matrices T_z1..T_z6 (rrrur3.md §3.1, with E3: T_z6(3,3) = 1).
Matrix4d Tz(int kind, double value) {
  Matrix4d T = Matrix4d::Identity();
  if (kind <= 3) {
    T(kind - 1, 3) = value;
  } else {
    const double c = std::cos(value), s = std::sin(value);
    if (kind == 4) T.block<3, 3>(0, 0) << 1, 0, 0, 0, c, -s, 0, s, c;
    if (kind == 5) T.block<3, 3>(0, 0) << c, 0, s, 0, 1, 0, -s, 0, c;
    if (kind == 6) T.block<3, 3>(0, 0) << c, -s, 0, s, c, 0, 0, 0, 1;
  }
  return T;
}

TEST(Rrrur3Kinematics, V1_ElementaryMatricesAreRotations) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int n = 0; n < test::kRandomSamples; ++n) {
    const double a = angle(rng);
    for (const Eigen::Matrix3d& R : {core::Rx(a), core::Ry(a), core::Rz(a)}) {
      // Products of O(1) entries: round-off of a few ulps.
      EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-15);
      EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
    }
    EXPECT_EQ(Tz(6, a)(2, 2), 1.0);  // E3
    EXPECT_EQ(core::Rz(a)(2, 2), 1.0);
  }
  const Eigen::Matrix3d S = core::skew(Eigen::Vector3d(0.3, 0.0, 0.0));  // S_z1 (E4)
  EXPECT_EQ(S(0, 0), 0.0);
  EXPECT_TRUE((S + S.transpose()).isZero(0.0));
}

TEST(Rrrur3Kinematics, V2_LiteralTransformProductEqualsFrameChain) {
  const Model model(Parameters::thesis());
  std::mt19937 rng(2);
  for (int i = 0; i < kChains; ++i) {
    const ChainParameters& c = model.parameters.chain[i];
    for (int n = 0; n < test::kRandomSamples; ++n) {
      const Vector6d q = test::randomChainQ(rng);
      // (2.2.11)–(2.2.14), factor by factor.
      const Matrix4d T02 = Tz(6, c.beta10) * Tz(2, c.h21), T24 = Tz(4, c.beta32) * Tz(2, c.h43);
      const Matrix4d T46 = Tz(6, q[0]) * Tz(2, c.h65), T68 = Tz(4, q[1]) * Tz(2, c.h87);
      const Matrix4d T810 = Tz(4, q[2]) * Tz(2, c.h109), T1012 = Tz(4, q[3]) * Tz(6, q[4]);
      const Matrix4d T1215 = Tz(2, c.h1312) * Tz(6, q[5]) * Tz(2, c.h1514);
      const Matrix4d T1517 = Tz(6, c.beta1615) * Tz(5, c.beta1716);
      const Matrix4d T04 = T02 * T24;
      const Matrix4d T5 = T04 * Tz(6, q[0]), T7 = T04 * T46 * Tz(4, q[1]), T9 = T04 * T46 * T68 * Tz(4, q[2]);
      const Matrix4d T11 = T04 * T46 * T68 * T810 * Tz(4, q[3]), T12 = T04 * T46 * T68 * T810 * T1012;
      const Matrix4d T14 = T12 * Tz(2, c.h1312) * Tz(6, q[5]), T17 = T04 * T46 * T68 * T810 * T1012 * T1215 * T1517;
      const ChainFrames f = chainFrames(model.chain[i], q);
      const auto check = [](const Matrix4d& T, const Eigen::Matrix3d& R, const Eigen::Vector3d& o) {
        // Products of ≤ 16 factors of O(1) entries and O(0.2 m) offsets: ~1e-16 per product.
        EXPECT_LT((T.block<3, 3>(0, 0) - R).cwiseAbs().maxCoeff(), 1e-13);
        EXPECT_LT((T.block<3, 1>(0, 3) - o).cwiseAbs().maxCoeff(), 1e-13);
      };
      check(T5, f.R5, f.O4);
      check(T7, f.R7, f.O6);
      check(T9, f.R9, f.O8);
      check(T11, f.R11, f.O10);
      check(T12, f.R12, f.O10);
      check(T14, f.R14, f.O13);
      check(T17, f.R17, f.P);
    }
  }
}

TEST(Rrrur3Kinematics, JacobianEqualsFiniteDifferenceOfFk) {
  const Model model(Parameters::thesis());
  std::mt19937 rng(3);
  for (int n = 0; n < test::kRandomSamples; ++n) {
    const int i = n % kChains;
    // Rates of O(1) rad/s keep the difference truncation h²/6 |d³/dt³| near 1e-10.
    const Vector6d q = test::randomChainQ(rng), qd = test::randomChainQ(rng) / M_PI;
    const ChainFrames f = chainFrames(model.chain[i], q);
    const auto pose = [&](double t) {
      const ChainFrames g = chainFrames(model.chain[i], q + t * qd);
      Eigen::Matrix<double, 12, 1> x;
      x << g.P, Eigen::Map<const Eigen::Matrix<double, 9, 1>>(g.R17.data());
      return Eigen::VectorXd(x);
    };
    const Eigen::VectorXd d = mechsim::test::centralDifference(pose, 0.0, 1e-5);
    const Vector6d V = chainJacobian(f) * qd;
    const Eigen::Matrix3d Rdot = Eigen::Map<const Eigen::Matrix3d>(d.data() + 3);
    // Central difference with h = 1e-5 on O(1) data: truncation ~h² = 1e-10.
    EXPECT_LT((V.head<3>() - d.head<3>()).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((core::skew(V.tail<3>()) * f.R17 - Rdot).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(Rrrur3Kinematics, RateRecursionEqualsFiniteDifferences) {
  const Model model(Parameters::thesis());
  std::mt19937 rng(4);
  for (int n = 0; n < test::kRandomSamples; ++n) {
    const int i = n % kChains;
    // Rates of O(1) rad/s (see the truncation estimates below).
    const Vector6d q0 = test::randomChainQ(rng), qd0 = test::randomChainQ(rng) / M_PI, qdd = test::randomChainQ(rng) / M_PI;
    // A quadratic joint path q(t) = q0 + qd0 t + ½ qdd t²; body points and axes along it.
    const auto q = [&](double t) { return Vector6d(q0 + qd0 * t + 0.5 * qdd * t * t); };
    const ChainFrames f = chainFrames(model.chain[i], q0);
    const ChainMotion m = chainMotion(f, qd0, qdd);
    for (int b = 0; b < kLinks; ++b) {
      const int j = kLinkJoint[b];
      const Eigen::Vector3d cog = model.chain[i].links[b].centerOfMass;
      const auto point = [&](double t) {
        const ChainFrames g = chainFrames(model.chain[i], q(t));
        return Eigen::VectorXd(g.point[j] + g.linkRotation(b) * cog);
      };
      // Body frames 5, 7, 9, 12 have their origins at o_j of the joint that moves them.
      const Eigen::Vector3d x = f.point[j] + f.linkRotation(b) * cog;
      const double h = 1e-4;
      const Eigen::Vector3d v = mechsim::test::centralDifference(point, 0.0, h);
      const Eigen::Vector3d a = (point(h) - 2.0 * point(0.0) + point(-h)) / (h * h);
      // First difference ~h² = 1e-8 truncation; second difference ~h² plus round-off 1e-16/h² = 1e-8.
      EXPECT_LT((m.velocity(f, j, x) - v).norm(), 1e-7);
      EXPECT_LT((m.acceleration(f, j, x) - a).norm(), 1e-6);
      const auto rotation = [&](double t) {
        const ChainFrames g = chainFrames(model.chain[i], q(t));
        return Eigen::Matrix3d(g.linkRotation(b));
      };
      const Eigen::Matrix3d Rdot = (rotation(h) - rotation(-h)) / (2.0 * h);
      const Eigen::Matrix3d Rddot = (rotation(h) - 2.0 * rotation(0.0) + rotation(-h)) / (h * h);
      const Eigen::Matrix3d R = f.linkRotation(b);
      EXPECT_LT((core::skew(m.omega[j]) * R - Rdot).cwiseAbs().maxCoeff(), 1e-7);
      const Eigen::Matrix3d W = core::skew(m.omega[j]);
      EXPECT_LT(((core::skew(m.alpha[j]) + W * W) * R - Rddot).cwiseAbs().maxCoeff(), 1e-6);
    }
  }
}

TEST(Rrrur3Kinematics, V7_JacobianDeterminantFormula) {
  const Model model(Parameters::thesis());
  const ChainGeometry& g = model.chain[0];
  std::mt19937 rng(5);
  for (int n = 0; n < test::kRandomSamples; ++n) {
    const int i = n % kChains;
    const Vector6d q = test::randomChainQ(rng);
    const double expected = g.h87 * g.h109 * g.h1312 * std::sin(q[2]) * std::cos(q[4]) * std::sin(q[1] + q[2] + q[3]);
    const double det = chainJacobian(chainFrames(model.chain[i], q)).determinant();
    // LU determinant of a 6×6 with O(0.3 m) entries: relative round-off ~1e-14; 1e-10 per rrrur3.md V7, with
    // an absolute floor at 1e-10 of the largest possible value for near-zero samples.
    const double scale = g.h87 * g.h109 * g.h1312;
    EXPECT_NEAR(det, expected, 1e-10 * std::max(std::abs(expected), 1e-3 * scale)) << "chain " << i + 1;
  }
}

}  // namespace
}  // namespace mechsim::rrrur3
