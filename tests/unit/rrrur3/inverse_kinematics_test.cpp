// Closed-form IK, branch codes, rate IK and IK errors (rrrur3.md §5; tests V5, V6, V10, V12 (joints)).
#include <gtest/gtest.h>

#include <set>

#include "mechsim/rrrur3/errors.hpp"
#include "mechsim/rrrur3/thesis_trajectory.hpp"
#include "mechsim/test/finite_difference.hpp"
#include "rrrur3_test_util.hpp"

namespace mechsim::rrrur3 {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(Rrrur3Ik, V5_EveryBranchClosesAndContainsTheGenerator) {
  const Model model(Parameters::thesis());
  std::mt19937 rng(11);
  int totalSolutions = 0;
  for (int n = 0; n < test::kRandomSamples; ++n) {
    const int i = n % kChains;
    const Vector6d q = test::randomChainQ(rng);
    const PlatformPose pose = test::chainTipPose(model, i, q);
    const std::vector<ChainSolution> all = solveChainAll(model, i, pose);
    ASSERT_LE(all.size(), 8u);
    std::set<int> codes;
    bool found = false;
    for (const ChainSolution& s : all) {
      EXPECT_TRUE(codes.insert(s.code).second) << "duplicate code " << s.code;
      // Closed form from exact data: round-off of a few atan2/acos on O(0.3 m) lengths (rrrur3.md V5: 1e-12).
      EXPECT_LT(test::closureError(chainFrames(model.chain[i], s.q), pose), 1e-12) << "code " << s.code;
      // Wrapped angles equal to round-off amplified by 1/sin θ98 near fully stretched arms: 1e-9 (rrrur3.md
      // V5).
      found = found || test::wrappedDistance(s.q, q) < 1e-9;
    }
    EXPECT_TRUE(found) << "chain " << i + 1 << " sample " << n << ": generating q not among " << all.size();
    totalSolutions += static_cast<int>(all.size());
  }
  EXPECT_GT(totalSolutions, test::kRandomSamples);  // more than one branch is usually real
}

TEST(Rrrur3Ik, V6_CodesAreReadOffTheSolutionAndSelectIt) {
  const Model model(Parameters::thesis());
  std::mt19937 rng(12);
  for (int n = 0; n < test::kRandomSamples; ++n) {
    const int i = n % kChains;
    const PlatformPose pose = test::chainTipPose(model, i, test::randomChainQ(rng));
    for (const ChainSolution& s : solveChainAll(model, i, pose)) {
      if (s.serialSingular) continue;  // the bits are undefined on a factor's zero
      EXPECT_EQ(branchCode(s.q), s.code);
      EXPECT_EQ(solveChain(model, i, pose, s.code), s.q);  // same arithmetic: bit-identical
    }
    EXPECT_EQ(branchCode(solveChainAll(model, i, pose).front().q), solveChainAll(model, i, pose).front().code);
  }
}

TEST(Rrrur3Ik, V10_StructuralIdentitiesOnBranchAZero) {
  const Model model(Parameters::thesis());
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> azimuth(-M_PI, M_PI), tilt(-40.0 * kDeg, 40.0 * kDeg);
  int checked = 0;
  for (int n = 0; n < 3 * test::kRandomSamples; ++n) {
    const double phi = azimuth(rng), theta = tilt(rng), psi = azimuth(rng);
    Vector6d task;
    task << 0.0, 0.0, 0.19, phi, theta, psi;
    const PlatformPose pose = poseFromTask(task);
    for (int i = 0; i < kChains; ++i) {
      Vector6d q;
      try {
        q = solveChain(model, i, pose, 0);
      } catch (const core::UnreachableError&) {
        continue;  // the identities concern θ54 and A, which exist only where the chain reaches
      }
      const double beta10 = model.parameters.chain[i].beta10;
      // atan2/acos of exact trigonometric data: 1e-12 rad.
      EXPECT_NEAR(wrapAngle(q[0] - std::atan2(-std::sin(theta) * std::cos(phi - beta10), std::cos(theta))), 0.0, 1e-12);
      EXPECT_NEAR(std::cos(q[1] + q[2] + q[3]), std::sin(theta) * std::sin(phi - beta10), 1e-12);
      // θ54 does not depend on ψ.
      Vector6d other = task;
      other[5] = psi + 1.0;
      try {
        EXPECT_NEAR(wrapAngle(solveChain(model, i, poseFromTask(other), 0)[0] - q[0]), 0.0, 1e-12);
      } catch (const core::UnreachableError&) {
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 100);
}

TEST(Rrrur3Ik, RateIkEqualsFiniteDifferencesOfPositionIk) {
  const Model model(Parameters::thesis());
  const core::QuinticPoseTrajectory path = thesisTrajectory();
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(-1.0, 1.0), time(0.0, kThesisDuration);
  for (int n = 0; n < test::kRandomSamples; ++n) {
    // Around a random thesis pose, a random smooth motion with ω(0) = w and α(0) = al:
    // R(t) = exp([w t + ½ al t²]) R0 (d²/dt² at 0 of the rotation vector's exponential is al + w×w× ).
    const PlatformPose pose0 = poseFromTask(path.at(time(rng)).position);
    const Eigen::Vector3d v(u(rng), u(rng), u(rng)), a(u(rng), u(rng), u(rng));
    const Eigen::Vector3d w(u(rng), u(rng), u(rng)), al(u(rng), u(rng), u(rng));
    const auto pose = [&](double t) {
      const Eigen::Vector3d rv = 0.5 * (w * t + 0.5 * al * t * t);
      const double angle = rv.norm();
      PlatformPose p;
      p.P = pose0.P + 0.05 * (v * t + 0.5 * a * t * t);
      p.R = (angle > 0.0 ? Eigen::AngleAxisd(angle, rv / angle).toRotationMatrix() : Eigen::Matrix3d::Identity()) * pose0.R;
      return p;
    };
    const JointVector q0 = inverseKinematics(model, pose0);
    const JointVector qd = velocityIk(model, q0, (Vector6d() << 0.05 * v, 0.5 * w).finished());
    const JointVector qdd = accelerationIk(model, q0, qd, (Vector6d() << 0.05 * a, 0.5 * al).finished());
    const double h = 1e-4;
    const auto step = [&](double t) {  // wrapped q(t) − q(0), so angles near ±π difference correctly
      JointVector d = inverseKinematics(model, pose(t)) - q0;
      for (int k = 0; k < d.size(); ++k) d[k] = wrapAngle(d[k]);
      return d;
    };
    const JointVector fd1 = (step(h) - step(-h)) / (2.0 * h), fd2 = (step(h) + step(-h)) / (h * h);
    // Rates O(1) rad/s: central difference truncation h²/6 |q'''| ~ 1e-9; second difference adds
    // round-off 1e-16/h² = 1e-8 and truncation h²/12 |q''''| ~ 1e-9.
    EXPECT_LT(mechsim::test::relativeError(qd, fd1), 1e-7) << n;
    EXPECT_LT(mechsim::test::relativeError(qdd, fd2), 1e-6) << n;
  }
}

TEST(Rrrur3Ik, V12_JointsAreThreeFoldSymmetric) {
  Parameters p = Parameters::thesis();
  p.platformCogAtCentre = true;
  const Model model(p);
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Matrix3d Rz120 = core::Rz(120.0 * kDeg);
  int checked = 0;
  for (int n = 0; n < test::kRandomSamples; ++n) {
    Vector6d task;
    task << 0.05 * u(rng), 0.05 * u(rng), 0.19 + 0.05 * u(rng), M_PI * u(rng), 0.5 * u(rng), M_PI * u(rng);
    const PlatformPose pose = poseFromTask(task);
    const PlatformPose rotated{Rz120 * pose.P, Rz120 * pose.R * Rz120.transpose()};
    JointVector q, qr;
    try {
      q = inverseKinematics(model, pose);
      qr = inverseKinematics(model, rotated);
    } catch (const core::UnreachableError&) {
      continue;
    }
    for (int i = 0; i < kChains; ++i)  // round-off of the rotated data: 1e-10 (rrrur3.md V12)
      EXPECT_LT(test::wrappedDistance(qr.segment<6>(6 * ((i + 1) % 3)), q.segment<6>(6 * i)), 1e-10);
    ++checked;
  }
  EXPECT_GE(checked, 100);
}

TEST(Rrrur3Ik, ErrorsNameTheChainAndReason) {
  const Model model(Parameters::thesis());
  // Far above the workspace: |oU − o76| > h87 + h109 for every code, but the U plane is reachable.
  Vector6d task;
  task << 0.0, 0.0, 0.60, 0.0, 0.0, 0.0;
  try {
    inverseKinematics(model, poseFromTask(task));
    FAIL() << "unreachable pose accepted";
  } catch (const UnreachableReach& e) {
    EXPECT_EQ(e.failure.chain, 1);
    EXPECT_EQ(e.failure.code, 0);
    EXPECT_NE(std::string(e.what()).find("chain 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("c98"), std::string::npos) << e.what();
  }
  // Far to the side: the 3R plane of chain 1 (normal x̂ at θ54 = 0) is 0.5 m from o1413.
  task << 0.5, 0.0, 0.2, 0.0, 0.0, 0.0;
  EXPECT_THROW(solveChain(model, 0, poseFromTask(task), 0), UnreachableUPlane);
  // A 90° tilt about the chain-1 radial axis puts the platform normal along k4 of chain 1.
  PlatformPose tilted{Eigen::Vector3d(0.0, 0.0, 0.2), core::Rx(M_PI / 2.0)};
  try {
    solveChainAll(model, 0, tilted);
    FAIL() << "orientation singularity accepted";
  } catch (const OrientationSingular& e) {
    EXPECT_EQ(e.failure.chain, 1);
    EXPECT_NE(std::string(e.what()).find("sin A"), std::string::npos) << e.what();
  }
  // Serial singularity: θ98 = 0 (links 2 and 3 aligned) refuses rate IK, naming the factor.
  Vector6d q;
  q << 0.1, 0.4, 0.0, 0.3, 0.2, 0.1;
  JointVector all = JointVector::Zero();
  all.segment<6>(6) = q;
  try {
    velocityIk(model, all, Vector6d::Zero());
    FAIL();
  } catch (const SerialSingular& e) {
    EXPECT_TRUE(e.failure.chain == 1 || e.failure.chain == 2) << e.what();  // chain 1 is all zeros
  }
  q.setConstant(NAN);
  EXPECT_THROW(poseFromTask(q), core::InvalidInputError);
  EXPECT_THROW(solveChainAll(model, 2, PlatformPose{Eigen::Vector3d(NAN, 0, 0), Eigen::Matrix3d::Identity()}),
               core::InvalidInputError);
  EXPECT_THROW(solveChain(model, 0, tilted, 9), core::InvalidInputError);
}

TEST(Rrrur3Ik, TrackingReportsABranchSwitch) {
  const Model model(Parameters::thesis());
  // A chain-1 joint path that crosses θ98 = 0 transversally (elbow through straight): the poses it
  // generates are followed by nearest-solution tracking onto code 1 (b_E), which must be reported.
  Vector6d q;
  q << 0.2, 0.9, 0.3, -0.4, 0.3, 0.2;
  BranchTracker tracker;
  EXPECT_LT(test::wrappedDistance(tracker.trackChain(model, 0, test::chainTipPose(model, 0, q)), q), 1e-12);
  int switchedAt = -1;
  for (int k = 1; k <= 60 && switchedAt < 0; ++k) {
    q[2] -= 0.01;  // θ98: 0.3 → −0.3, never exactly 0 (0.3 − 0.01 k ≠ 0 in floating point)
    q[1] -= 0.01;
    try {
      const Vector6d tracked = tracker.trackChain(model, 0, test::chainTipPose(model, 0, q));
      EXPECT_LT(test::wrappedDistance(tracked, q), 1e-9) << k;  // before the crossing it follows q
    } catch (const BranchSwitch& e) {
      switchedAt = k;
      EXPECT_EQ(e.chain, 1);
      EXPECT_EQ(e.oldCode, 0);
      EXPECT_EQ(e.newCode, 1);
    }
  }
  EXPECT_EQ(switchedAt, 31);  // the first sample with θ98 < 0
}

}  // namespace
}  // namespace mechsim::rrrur3
