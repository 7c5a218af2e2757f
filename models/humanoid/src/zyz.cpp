#include "mechsim/humanoid/zyz.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "mechsim/core/rotations.hpp"

namespace mechsim::humanoid {

ZyzAngles matrixToZyzInterface(const Eigen::Matrix3d& R, double tol) {
  ZyzAngles z;
  const double theta = std::atan2(std::hypot(R(0, 2), R(1, 2)), R(2, 2));
  if (std::sin(theta) >= tol) {
    z.angles << std::atan2(R(1, 2), R(0, 2)), theta, std::atan2(R(2, 1), -R(2, 0));
    return z;
  }
  z.degenerate = true;
  z.angles << (R(2, 2) > 0 ? std::atan2(R(1, 0), R(0, 0)) : std::atan2(-R(1, 0), -R(0, 0))), theta, 0.0;
  return z;
}

std::string zyzWarning(const std::string& what, const ZyzAngles& z) {
  std::ostringstream os;
  os << what << ": ZYZ degenerate at theta = " << z.angles[1] << " rad (psi set to 0, phi carries the yaw)";
  return os.str();
}

ZyzRates angularVelocityToZyzInterface(const Eigen::Vector3d& angles, const Eigen::Vector3d& omega, double tol) {
  ZyzRates r;
  r.singular = std::abs(std::sin(angles[1])) < tol;
  if (r.singular) r.rates.setConstant(std::numeric_limits<double>::quiet_NaN());
  else r.rates = core::angularVelocityToZyzRates(angles, omega, tol);
  return r;
}

std::string zyzRatesWarning(const std::string& what, double theta, double tol) {
  std::ostringstream os;
  os << "ZYZ rates singular at theta_c = " << theta << " rad (|sin theta_c| < zyz.singular_tol = " << tol << "): " << what
     << ".phi.dot, " << what << ".theta.dot, " << what << ".psi.dot are NaN";
  return os.str();
}

}  // namespace mechsim::humanoid
