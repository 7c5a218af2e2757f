// Loop-closure constraints of rrrur3.md §8.2: Φ vanishes on IK solutions, G = ∂Φ/∂q there, and
// γ = J̇ v equals the difference of G along the motion.
#include <gtest/gtest.h>

#include "mechsim/rrrur3/closed_loop.hpp"
#include "mechsim/rrrur3/forward_dynamics.hpp"
#include "rrrur3_test_util.hpp"

namespace mechsim::rrrur3 {
namespace {

TEST(Rrrur3ClosedLoop, ConstraintsJacobianAndBias) {
  const Model model(Parameters::thesis());
  std::mt19937 rng(51);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < test::kRandomSamples; ++n) {
    JointVector q;
    const PlatformPose pose = test::randomReachablePose(model, rng, q);
    PlatformMotion m;
    m.pose = pose;
    m.velocity = 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    m.omega = Eigen::Vector3d(u(rng), u(rng), u(rng));
    const JointVector v = velocityIk(model, q, m.twist());
    const auto frames = allFrames(model, q);
    EXPECT_LT(closureResidual(frames).cwiseAbs().maxCoeff(), 1e-12);  // IK closes to 1e-12
    const ClosureJacobian G = closureJacobian(frames);
    EXPECT_LT((G * v).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, v.cwiseAbs().maxCoeff()));
    // Central differences along a random joint direction, h = 1e-6: truncation ~1e-12, round-off
    // 1e-16/1e-6 = 1e-10.
    const JointVector d = JointVector::NullaryExpr([&] { return u(rng); });
    const double h = 1e-6;
    const ClosureVector dPhi =
        (closureResidual(allFrames(model, q + h * d)) - closureResidual(allFrames(model, q - h * d))) / (2 * h);
    EXPECT_LT((dPhi - G * d).cwiseAbs().maxCoeff(), 1e-8);
    const ClosureVector dGv = (closureJacobian(allFrames(model, q + h * v)) - closureJacobian(allFrames(model, q - h * v))) * v / (2 * h);
    EXPECT_LT((closureBias(frames, v) - dGv).cwiseAbs().maxCoeff(), 1e-7 * std::max(1.0, v.squaredNorm()));
  }
}

TEST(Rrrur3ClosedLoop, MassMatrixIsTheAccelerationPartOfTheResidual) {
  const Model model(Parameters::thesis());
  const ClosedLoopSystem system(model);
  std::mt19937 rng(52);
  for (int n = 0; n < 20; ++n) {
    JointVector q;
    test::randomReachablePose(model, rng, q);
    Eigen::MatrixXd M;
    system.massMatrix(q, M);
    Eigen::VectorXd r0(18), r1(18);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(18), u = Eigen::VectorXd::Zero(6);
    system.motionResidual(0, q, zero, zero, u, r0);
    for (int k = 0; k < 18; ++k) {
      system.motionResidual(0, q, zero, Eigen::VectorXd::Unit(18, k), u, r1);
      // CRBA against RNEA differences: round-off on entries of O(1e-3 kg·m²).
      EXPECT_LT((r1 - r0 - M.col(k)).cwiseAbs().maxCoeff(), 1e-14);
    }
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-16);
  }
}

}  // namespace
}  // namespace mechsim::rrrur3
