#pragma once
// Shared helpers of the rrrur3 test suites: seeded random configurations and pose errors.
#include <Eigen/Core>
#include <cmath>
#include <random>

#include "mechsim/core/error.hpp"
#include "mechsim/core/rotations.hpp"
#include "mechsim/rrrur3/chain_kinematics.hpp"
#include "mechsim/rrrur3/inverse_kinematics.hpp"
#include "mechsim/rrrur3/platform.hpp"

namespace mechsim::rrrur3::test {

inline constexpr int kRandomSamples = 200;  // rrrur3.md §11: "random" means at least 100 seeded samples

inline Vector6d randomChainQ(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  Vector6d q;
  for (int j = 0; j < 6; ++j) q[j] = angle(rng);
  return q;
}

// Max-norm of T_017 − T_0P (rotation entries unitless, lengths in m), as rrrur3.md §5.1 measures closure.
inline double closureError(const ChainFrames& f, const PlatformPose& pose) {
  return std::max((f.R17 - pose.R).cwiseAbs().maxCoeff(), (f.P - pose.P).cwiseAbs().maxCoeff());
}

inline PlatformPose chainTipPose(const Model& model, int chain, const Vector6d& q) {
  const ChainFrames f = chainFrames(model.chain[chain], q);
  return {f.P, f.R17};
}

// A pose near the thesis workspace that every chain reaches on code 0 away from serial
// singularities; q receives the IK solution.
inline PlatformPose randomReachablePose(const Model& model, std::mt19937& rng, JointVector& q) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    Vector6d task;
    task << 0.07 * u(rng), 0.07 * u(rng), 0.195 + 0.055 * u(rng), M_PI * u(rng), 0.5 * u(rng), M_PI * u(rng);
    const PlatformPose pose = poseFromTask(task);
    try {
      q = inverseKinematics(model, pose);
      for (int i = 0; i < kChains; ++i) requireSerialRegular(i, q.segment<6>(6 * i), 0);
      return pose;
    } catch (const core::ModelError&) {
    }
  }
}

inline double wrappedDistance(const Vector6d& a, const Vector6d& b) {
  double d = 0.0;
  for (int j = 0; j < 6; ++j) d = std::max(d, std::abs(wrapAngle(a[j] - b[j])));
  return d;
}

}  // namespace mechsim::rrrur3::test
