#include "mechsim/rrrur3/platform.hpp"

#include "mechsim/core/error.hpp"
#include "mechsim/core/rotations.hpp"

namespace mechsim::rrrur3 {

Vector6d PlatformMotion::twist() const { return (Vector6d() << velocity, omega).finished(); }
Vector6d PlatformMotion::accelerations() const { return (Vector6d() << acceleration, alpha).finished(); }

PlatformPose poseFromTask(const Vector6d& task) {
  if (!task.allFinite()) throw core::InvalidInputError("rrrur3: non-finite platform pose (x, y, z, phi, theta, psi)");
  return {task.head<3>(), core::zyzToMatrix(task.tail<3>())};
}

PlatformMotion motionFromTask(const Vector6d& task, const Vector6d& rates, const Vector6d& accelerations) {
  if (!rates.allFinite() || !accelerations.allFinite())
    throw core::InvalidInputError("rrrur3: non-finite platform velocity or acceleration");
  PlatformMotion m;
  m.pose = poseFromTask(task);
  const Eigen::Vector3d angles = task.tail<3>(), angleRates = rates.tail<3>();
  m.velocity = rates.head<3>();
  m.omega = core::zyzRatesToAngularVelocity(angles, angleRates);
  m.acceleration = accelerations.head<3>();
  m.alpha = core::zyzToAngularAcceleration(angles, angleRates, accelerations.tail<3>());
  return m;
}

}  // namespace mechsim::rrrur3
