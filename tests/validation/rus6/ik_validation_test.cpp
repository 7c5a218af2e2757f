// rus6.md §10 tests 4, 5, 7, 9 along the thesis trajectory in both assembly modes: loop closure, the
// branch, the S-joint angles and the rates/accelerations against central differences.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "mechsim/core/rotations.hpp"
#include "rus6_test_helpers.hpp"

namespace {

using namespace mechsim::rus6;
using namespace mechsim::rus6::test;
using mechsim::core::Rx;
using mechsim::core::Rz;

TEST(Rus6IkValidation, LoopClosesAlongTheTrajectoryInBothModes) {
  const Model model = makeModel();
  double worst = 0;
  for (AssemblyMode mode : kModes)
    for (double t : sampleTimes()) {
      const IkSolution ik = solveTrajectory(model, t, mode, IkLevel::position);
      for (int i = 0; i < kLegs; ++i) {
        const LegKinematics& k = ik.legs[i].k;
        const PlatformPoint p = platformPoint(model.leg(i), ik.platform);
        worst = std::max({worst, std::abs((p.S - k.B).norm() - model.leg(i).d9),  // |S − B| = d9
                          (k.B + model.leg(i).d9 * k.Q8.col(1) - p.S).norm(),     // B + d9 y8 = S
                          // (2.1): A + d6 y5 + d9 y8 = R_p + Qp s
                          (k.A + model.leg(i).d6 * k.Q5.col(1) + model.leg(i).d9 * k.Q8.col(1) -
                           ik.platform.r - ik.platform.Q * model.leg(i).s)
                              .norm()});
      }
    }
  EXPECT_LT(worst, 1e-12);  // metres; closed form, only round-off of O(1e-16 · 0.5 m)
}

TEST(Rus6IkValidation, BranchStaysOnTheModeTableAndModesMirrorTheRod) {
  const Model model = makeModel();
  for (double t : sampleTimes()) {
    const IkSolution a = solveTrajectory(model, t, AssemblyMode::A, IkLevel::position);
    const IkSolution b = solveTrajectory(model, t, AssemblyMode::B, IkLevel::position);
    const Branch sa = assemblyBranch(AssemblyMode::A), sb = assemblyBranch(AssemblyMode::B);
    for (int i = 0; i < kLegs; ++i) {
      EXPECT_EQ(branchSign(a.legs[i].k), sa[i]) << "t=" << t << " leg " << i + 1;
      EXPECT_EQ(branchSign(b.legs[i].k), sb[i]) << "t=" << t << " leg " << i + 1;
      EXPECT_LT(std::abs(a.legs[i].k.theta[2]), M_PI / 2);
      EXPECT_LT(std::abs(b.legs[i].k.theta[2]), M_PI / 2);
      // θ8^B = θ8^A and θ7^B = −θ7^A (rus6.md §5.3); round-off of atan2/asin only.
      EXPECT_NEAR(a.legs[i].k.theta[2], b.legs[i].k.theta[2], 1e-12);
      EXPECT_NEAR(a.legs[i].k.theta[1], -b.legs[i].k.theta[1], 1e-12);
    }
  }
}

TEST(Rus6IkValidation, SJointAnglesReproduceTheRelativeRotation) {
  const Model model = makeModel();
  for (AssemblyMode mode : kModes)
    for (double t : sampleTimes()) {
      const IkSolution ik = solveTrajectory(model, t, mode, IkLevel::position);
      for (int i = 0; i < kLegs; ++i) {
        const LegSolution& leg = ik.legs[i];
        const Eigen::Vector3d& s = leg.sJoint.angles;
        const Eigen::Matrix3d lhs = Rz(s[0]) * Rx(s[1]) * Rz(s[2]);
        const Eigen::Matrix3d rhs = leg.k.Q8.transpose() * ik.platform.Q * Rz(model.parameters().legs[i].delta13);
        EXPECT_LT((lhs - rhs).cwiseAbs().maxCoeff(), 1e-12);  // rotation entries; round-off only
        EXPECT_GT(s[1], 0.0);
        EXPECT_LT(s[1], M_PI);
      }
    }
}

TEST(Rus6IkValidation, RatesAndAccelerationsMatchCentralDifferences) {
  const Model model = makeModel();
  const double h = 1e-5;
  for (AssemblyMode mode : kModes)
    for (double t : sampleTimes(0.1)) {
      if (t < h || t > 10 - h) continue;  // the profile is clamped outside [0, t_f]
      const IkSolution ik = solveTrajectory(model, t, mode);
      const IkSolution plus = solveTrajectory(model, t + h, mode), minus = solveTrajectory(model, t - h, mode);
      const Eigen::VectorXd rateFd = wrapped(jointVector(plus, 0) - jointVector(minus, 0)) / (2 * h);
      const Eigen::VectorXd accelFd = (jointVector(plus, 1) - jointVector(minus, 1)) / (2 * h);
      // h = 1e-5 s: truncation h²/6·|x'''| ≲ 1e-11 (rates ~0.1 rad/s over 10 s), round-off ~1e-16/h.
      EXPECT_LT((jointVector(ik, 1) - rateFd).cwiseAbs().maxCoeff(), 1e-8) << modeName(mode) << " t=" << t;
      EXPECT_LT((jointVector(ik, 2) - accelFd).cwiseAbs().maxCoeff(), 1e-8) << modeName(mode) << " t=" << t;
      // The closed forms equal the 3×3 solves J θ̇ = Ṡ and J θ̈ = S̈ − c (round-off only).
      for (int i = 0; i < kLegs; ++i) {
        const LegKinematics& k = ik.legs[i].k;
        const PlatformPoint p = platformPoint(model.leg(i), ik.platform);
        EXPECT_LT((k.J.partialPivLu().solve(p.Sdot) - k.thetaDot).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_LT((k.J.partialPivLu().solve(p.Sddot - k.c) - k.thetaDdot).cwiseAbs().maxCoeff(), 1e-12);
      }
    }
}

}  // namespace
