#include "mechsim/rrrur3/thesis_trajectory.hpp"

#include <cmath>

namespace mechsim::rrrur3 {

namespace {
constexpr double kDeg = M_PI / 180.0;
}

// anguloI/anguloF are (ψ, θ, φ) (E31); stored here as (φ, θ, ψ).
Vector6d thesisStartPose() { return (Vector6d() << 0.070, 0.070, 0.140, 0.0, 25.0 * kDeg, 15.0 * kDeg).finished(); }
Vector6d thesisEndPose() { return (Vector6d() << -0.070, -0.070, 0.250, 0.0, -15.0 * kDeg, 25.0 * kDeg).finished(); }

core::QuinticPoseTrajectory thesisTrajectory() {
  return core::QuinticPoseTrajectory(thesisStartPose(), thesisEndPose(), 0.0, kThesisDuration);
}

PlatformMotion platformMotion(const core::PoseTrajectoryPoint& point) {
  PlatformMotion m;
  m.pose = poseFromTask(point.position);
  m.velocity = point.velocity.head<3>();
  m.omega = point.angularVelocity;
  m.acceleration = point.acceleration.head<3>();
  m.alpha = point.angularAcceleration;
  return m;
}

}  // namespace mechsim::rrrur3
