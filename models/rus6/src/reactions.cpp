#include "mechsim/rus6/reactions.hpp"

#include <cmath>

#include "mechsim/core/rotations.hpp"

namespace mechsim::rus6 {

Eigen::Vector3d uMomentAxis(const LegKinematics& k, UMomentAxis axis) {
  if (axis == UMomentAxis::thesis) return k.Q8.col(1);
  return k.Q5 * Eigen::Vector3d(0, std::cos(k.theta[1]), std::sin(k.theta[1]));  // y7 = Q5 Rx(θ7) e2
}

LocalReactions toThesisLocal(const LegKinematics& k, const LegReactions& r, UMomentAxis axis) {
  LocalReactions l;
  l.f5 = k.Q5.transpose() * r.F5;
  l.m5 = (k.Q5.transpose() * r.M5).tail<2>();
  l.f8 = k.Q8.transpose() * r.F8;
  l.m8 = r.M8.dot(uMomentAxis(k, axis));
  l.f9 = k.Q8.transpose() * r.F9;
  return l;
}

}  // namespace mechsim::rus6
