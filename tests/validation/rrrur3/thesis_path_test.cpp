// The thesis path (rrrur3.md §9) through IK, statics and inverse dynamics: reachability and continuity on the
// default branch, rate IK against differences, the structural identities, agreement of the three
// dynamics formulations and the power balance (V8, V10, V11, V13).
#include <gtest/gtest.h>

#include "mechsim/rrrur3/forward_dynamics.hpp"
#include "mechsim/rrrur3/inverse_dynamics.hpp"
#include "mechsim/rrrur3/reduced_statics.hpp"
#include "mechsim/rrrur3/thesis_trajectory.hpp"
#include "mechsim/test/finite_difference.hpp"
#include "rrrur3_test_util.hpp"

namespace mechsim::rrrur3 {
namespace {

constexpr double kDt = 0.01;  // rrrur3.md §11: the path is sampled at Δt ≤ 0.01 s
constexpr int kSamples = 501;

struct PathState {
  double t;
  PlatformMotion motion;
  JointVector q, qd, qdd;
};

PathState pathState(const Model& model, const core::QuinticPoseTrajectory& path, double t) {
  PathState s{t, platformMotion(path.at(t)), {}, {}, {}};
  s.q = inverseKinematics(model, s.motion.pose);
  s.qd = velocityIk(model, s.q, s.motion.twist());
  s.qdd = accelerationIk(model, s.q, s.qd, s.motion.accelerations());
  return s;
}

TEST(Rrrur3ThesisPath, V11_DefaultBranchReachesEverySampleContinuously) {
  const Model model(Parameters::thesis());
  const core::QuinticPoseTrajectory path = thesisTrajectory();
  BranchTracker tracker;
  JointVector previous;
  double largestJump = 0.0, smallestFactor = 1.0;
  for (int k = 0; k < kSamples; ++k) {
    const PlatformPose pose = poseFromTask(path.at(k * kDt).position);
    JointVector q;
    ASSERT_NO_THROW(q = inverseKinematics(model, pose)) << "t = " << k * kDt;
    for (int i = 0; i < kChains; ++i) {
      ASSERT_NO_THROW(requireSerialRegular(i, q.segment<6>(6 * i), 0)) << "t = " << k * kDt;
      smallestFactor = std::min(smallestFactor, serialFactors(q.segment<6>(6 * i)).cwiseAbs().minCoeff());
      EXPECT_LT(test::closureError(chainFrames(model.chain[i], q.segment<6>(6 * i)), pose), 1e-12);
    }
    JointVector tracked;
    ASSERT_NO_THROW(tracked = tracker.track(model, pose)) << "t = " << k * kDt;
    EXPECT_EQ(tracked, q);  // the tracking mode selects the same solutions (same arithmetic)
    if (k > 0)
      for (int i = 0; i < kChains; ++i)
        largestJump = std::max(largestJump, test::wrappedDistance(q.segment<6>(6 * i), previous.segment<6>(6 * i)));
    previous = q;
  }
  EXPECT_EQ(tracker.codes(), (BranchCodes{0, 0, 0}));
  // Joint rates along the path stay below ~1 rad/s, so no joint moves more than 0.01 rad per sample;
  // a branch jump would move by O(1) rad.
  EXPECT_LT(largestJump, 0.02);
  EXPECT_GT(smallestFactor, 1e-2);  // far from serial singularities
}

TEST(Rrrur3ThesisPath, V8_RateIkEqualsDifferencesOfPositionIk) {
  const Model model(Parameters::thesis());
  const core::QuinticPoseTrajectory path = thesisTrajectory();
  const double h = 1e-4;
  const auto q = [&](double t) { return inverseKinematics(model, poseFromTask(path.at(t).position)); };
  for (int k = 1; k < kSamples - 1; ++k) {
    const PathState s = pathState(model, path, k * kDt);
    const JointVector fd1 = (q(s.t + h) - q(s.t - h)) / (2.0 * h);
    const JointVector fd2 = (q(s.t + h) - 2.0 * s.q + q(s.t - h)) / (h * h);
    // Rates O(0.1 rad/s): truncation h²/6 |q'''| ~ 1e-10 of O(0.1); second difference round-off
    // 1e-16/h² = 1e-8 on accelerations of O(0.1): 1e-7 relative to max(1, |q̈|). rrrur3.md V8: 1e-7, 1e-6.
    EXPECT_LT(mechsim::test::relativeError(s.qd, fd1), 1e-7) << s.t;
    EXPECT_LT(mechsim::test::relativeError(s.qdd, fd2), 1e-6) << s.t;
  }
}

TEST(Rrrur3ThesisPath, V10_StructuralIdentitiesOnThePath) {
  const Model model(Parameters::thesis());
  const core::QuinticPoseTrajectory path = thesisTrajectory();
  for (int k = 0; k < kSamples; ++k) {
    const core::PoseTrajectoryPoint point = path.at(k * kDt);
    const PathState s = pathState(model, path, k * kDt);
    const double theta = point.position[4], thetaRate = point.velocity[4];
    const auto A = [&](int i) { return s.q[6 * i + 1] + s.q[6 * i + 2] + s.q[6 * i + 3]; };
    // Exact identities evaluated through atan2/acos/LU: round-off 1e-12.
    EXPECT_NEAR(s.q[0], -theta, 1e-12);
    EXPECT_NEAR(s.qd[0], -thetaRate, 1e-12);
    EXPECT_NEAR(wrapAngle(s.q[6] - s.q[12]), 0.0, 1e-12);
    EXPECT_NEAR(wrapAngle(A(0) - M_PI / 2.0), 0.0, 1e-12);
    EXPECT_NEAR(wrapAngle(A(1) + A(2) - M_PI), 0.0, 1e-12);
  }
}

TEST(Rrrur3ThesisPath, V13_FormulationsAgreeAlongThePath) {
  const Model model(Parameters::thesis());
  const core::QuinticPoseTrajectory path = thesisTrajectory();
  const OpenChainDynamics chains(model);
  NewtonEulerSolver solver;
  double largestTorque = 0.0, largestInertial = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    const PathState s = pathState(model, path, k * kDt);
    const Vector6d fe = thesisExternalLoad();
    const Vector6d full = inverseDynamics(model, solver, s.q, s.qd, s.qdd, fe).tau;
    const MechanismLoads loads = computeLoads(model, s.q, s.qd, s.qdd, fe);
    const ReducedSolution reduced = solveReduced(loads);
    const MultiplierSolution multiplier = solveMultiplierForm(model, chains, s.q, s.qd, s.qdd, fe);
    // Torques below 1 N·m on the path: 1e-10 N·m absolute (rrrur3.md V13, V18).
    EXPECT_LT((full - reduced.tau).cwiseAbs().maxCoeff(), 1e-10) << s.t;
    EXPECT_LT((full - multiplier.tau).cwiseAbs().maxCoeff(), 1e-10) << s.t;
    const Vector6d rest = statics(model, solver, s.q, fe).tau;
    EXPECT_LT((rest - solveReduced(computeLoads(model, s.q, JointVector::Zero(), JointVector::Zero(), fe)).tau)
                  .cwiseAbs()
                  .maxCoeff(),
              1e-10);
    largestTorque = std::max(largestTorque, rest.cwiseAbs().maxCoeff());
    largestInertial = std::max(largestInertial, (full - rest).cwiseAbs().maxCoeff());
  }
  // rrrur3.md §12: inertial contributions along the path are small compared with the static torques.
  EXPECT_LT(largestInertial, 0.1 * largestTorque);
}

TEST(Rrrur3ThesisPath, PowerOfActuatorsAndLoadEqualsEnergyRate) {
  const Model model(Parameters::thesis());
  const core::QuinticPoseTrajectory path = thesisTrajectory();
  const ClosedLoopSystem system(model);
  NewtonEulerSolver solver;
  const Vector6d fe = thesisExternalLoad();
  const auto energy = [&](double t) {
    const PathState s = pathState(model, path, t);
    return system.energy(s.q, s.qd);
  };
  std::vector<double> error, scale;
  for (int k = 1; k < kSamples - 1; ++k) {
    const PathState s = pathState(model, path, k * kDt);
    const Vector6d tau = inverseDynamics(model, solver, s.q, s.qd, s.qdd, fe).tau;
    double power = 0.0;
    for (int i = 0; i < kChains; ++i) power += tau[2 * i] * s.qd[6 * i + 1] + tau[2 * i + 1] * s.qd[6 * i + 2];
    const core::Wrench load = externalLoadWorld(model, s.motion.pose.R, fe);
    power += load.force.dot(s.motion.velocity) + load.moment.dot(s.motion.omega);
    const double h = 1e-4;
    const double dEdt = (energy(s.t + h) - energy(s.t - h)) / (2.0 * h);
    error.push_back(std::abs(power - dEdt));
    scale.push_back(std::abs(dEdt) + std::abs(power));
  }
  // dE/dt by central difference (h = 1e-4 s): truncation h²/6 |E'''| and round-off 1e-16·E/h ≈ 1e-12 W
  // against powers of O(0.01 W): 1e-6 of the largest power.
  const double largest = *std::max_element(scale.begin(), scale.end());
  EXPECT_LT(*std::max_element(error.begin(), error.end()), 1e-6 * largest);
}

}  // namespace
}  // namespace mechsim::rrrur3
