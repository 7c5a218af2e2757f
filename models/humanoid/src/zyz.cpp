#include "mechsim/humanoid/zyz.hpp"

#include <cmath>
#include <sstream>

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

}  // namespace mechsim::humanoid
