#include "mechsim/core/pose_trajectory.hpp"

#include <cmath>

#include "mechsim/core/error.hpp"
#include "mechsim/core/quintic_profile.hpp"
#include "mechsim/core/rotations.hpp"

namespace mechsim::core {

QuinticPoseTrajectory::QuinticPoseTrajectory(const Pose& start, const Pose& end, double startTime, double duration)
    : start_(start), end_(end), startTime_(startTime), duration_(duration) {
  if (!start.allFinite() || !end.allFinite() || !std::isfinite(startTime))
    throw InvalidInputError("QuinticPoseTrajectory: start pose, end pose and start time must be finite");
  if (!(duration > 0.0) || !std::isfinite(duration))
    throw InvalidInputError("QuinticPoseTrajectory: duration must be finite and > 0");
}

PoseTrajectoryPoint QuinticPoseTrajectory::at(double t) const {
  PoseTrajectoryPoint p;
  for (int k = 0; k < 6; ++k) {
    const ProfilePoint c = quinticProfile(start_[k], end_[k], startTime_, duration_, t);
    p.position[k] = c.position;
    p.velocity[k] = c.velocity;
    p.acceleration[k] = c.acceleration;
  }
  const Eigen::Vector3d angles = p.position.tail<3>(), rates = p.velocity.tail<3>();
  p.angularVelocity = zyzRatesToAngularVelocity(angles, rates);
  p.angularAcceleration = zyzToAngularAcceleration(angles, rates, p.acceleration.tail<3>());
  return p;
}

}  // namespace mechsim::core
