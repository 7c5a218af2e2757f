#pragma once
// Platform pose and motion from the task coordinates (x, y, z, φ, θ, ψ): R_P = Rz(φ) Ry(θ) Rz(ψ)
// (rrrur3.md §3.2; core's Z-Y-Z (α, β, γ) = (φ, θ, ψ)). Euler angles are only mapped forward, never
// recovered from R (the thesis path crosses θ = 0, rrrur3.md §8.6).
#include <Eigen/Core>

#include "mechsim/rrrur3/model.hpp"

namespace mechsim::rrrur3 {

struct PlatformPose {
  Eigen::Vector3d P = Eigen::Vector3d::Zero();      // origin of frame 17, world
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // frame 17 → world
};

struct PlatformMotion {
  PlatformPose pose;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero(), omega = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero(), alpha = Eigen::Vector3d::Zero();
  Vector6d twist() const;          // V_P = [ṗ; ω]
  Vector6d accelerations() const;  // A_P = [p̈; α]
};

PlatformPose poseFromTask(const Vector6d& task);
// Throws InvalidInputError on non-finite input.
PlatformMotion motionFromTask(const Vector6d& task, const Vector6d& rates, const Vector6d& accelerations);

}  // namespace mechsim::rrrur3
