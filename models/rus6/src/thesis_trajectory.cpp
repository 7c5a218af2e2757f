#include "mechsim/rus6/thesis_trajectory.hpp"

#include <cmath>

#include "mechsim/core/rotations.hpp"

namespace mechsim::rus6 {

Vector6d thesisStartPose() { return (Vector6d() << 0, 0, 0.3, 0, 0, 0).finished(); }

Vector6d thesisEndPose() {
  const double deg = M_PI / 180.0;
  return (Vector6d() << 0.07, 0.15, 0.25, 15 * deg, 30 * deg, 5 * deg).finished();
}

core::QuinticPoseTrajectory thesisTrajectory(double duration) {
  return core::QuinticPoseTrajectory(thesisStartPose(), thesisEndPose(), 0.0, duration);
}

PlatformMotion platformMotion(const core::PoseTrajectoryPoint& point) {
  PlatformMotion m;
  m.r = point.position.head<3>();
  m.Q = core::zyzToMatrix(point.position.tail<3>());
  m.v = point.velocity.head<3>();
  m.a = point.acceleration.head<3>();
  m.omega = point.angularVelocity;
  m.alpha = point.angularAcceleration;
  return m;
}

}  // namespace mechsim::rus6
