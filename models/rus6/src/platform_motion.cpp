#include "mechsim/rus6/platform_motion.hpp"

#include "mechsim/core/error.hpp"
#include "mechsim/core/rotations.hpp"

namespace mechsim::rus6 {

PlatformMotion platformMotionFromZyz(const Vector6d& pose, const Vector6d& rates, const Vector6d& accelerations) {
  if (!pose.allFinite() || !rates.allFinite() || !accelerations.allFinite())
    throw core::InvalidInputError("rus6: non-finite platform pose, velocity or acceleration");
  PlatformMotion m;
  const Eigen::Vector3d angles = pose.tail<3>(), angleRates = rates.tail<3>();
  m.r = pose.head<3>();
  m.Q = core::zyzToMatrix(angles);
  m.v = rates.head<3>();
  m.a = accelerations.head<3>();
  m.omega = core::zyzRatesToAngularVelocity(angles, angleRates);
  m.alpha = core::zyzToAngularAcceleration(angles, angleRates, accelerations.tail<3>());
  return m;
}

PlatformPoint platformPoint(const LegConstants& leg, const PlatformMotion& m) {
  PlatformPoint p;
  p.rho = m.Q * leg.s;
  p.S = m.r + p.rho;
  p.Sdot = m.v + m.omega.cross(p.rho);
  p.Sddot = m.a + m.alpha.cross(p.rho) + m.omega.cross(m.omega.cross(p.rho));
  return p;
}

}  // namespace mechsim::rus6
