#pragma once
// A platform pose trajectory: the 10-15-6 quintic on each of x, y, z and the Z-Y-Z angles α, β, γ,
// as both parallel-robot theses define their test motions, with the world-frame angular velocity
// and acceleration derived from the angle rates.
#include <Eigen/Core>

namespace mechsim::core {

struct PoseTrajectoryPoint {
  Eigen::Matrix<double, 6, 1> position, velocity, acceleration;  // (x, y, z, α, β, γ) and rates
  Eigen::Vector3d angularVelocity, angularAcceleration;          // world frame
};

class QuinticPoseTrajectory {
 public:
  using Pose = Eigen::Matrix<double, 6, 1>;
  // Throws InvalidInputError unless duration > 0 and all values are finite.
  QuinticPoseTrajectory(const Pose& start, const Pose& end, double startTime, double duration);
  PoseTrajectoryPoint at(double t) const;

 private:
  Pose start_, end_;
  double startTime_, duration_;
};

}  // namespace mechsim::core
