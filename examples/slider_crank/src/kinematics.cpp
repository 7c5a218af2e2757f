// Slider-crank kinematics: closed-form IK (triangle O-A-B), FK from the crank angle, constraints.
#include <Eigen/LU>
#include <cmath>
#include <string>

#include "mechsim/core/error.hpp"
#include "slider_crank.hpp"

namespace slider_crank {

using mechsim::core::ConstVectorRef;
using mechsim::core::VectorRef;

SliderCrank::SliderCrank(const Parameters& p) : p_(p) { validate(p_); }

void SliderCrank::inverseKinematics(double x, double xDot, double xDdot, CrankBranch branch, Eigen::Vector3d& q,
                                    Eigen::Vector3d& v, Eigen::Vector3d& a) const {
  const double la = p_.crankLength, lb = p_.rodLength;
  if (!std::isfinite(x) || !std::isfinite(xDot) || !std::isfinite(xDdot))
    throw mechsim::core::InvalidInputError("crank: non-finite slider target");
  // |OA| = a, |AB| = b, OB = x: the law of cosines gives θ; the branch picks the sign of sin θ.
  const double cosTheta = (la * la + x * x - lb * lb) / (2.0 * la * x);
  if (!(x > 0.0) || !(std::abs(cosTheta) <= 1.0))
    throw mechsim::core::UnreachableError("crank: slider position x = " + std::to_string(x) +
                                          " m is outside the reachable range (" + std::to_string(lb - la) + ", " +
                                          std::to_string(la + lb) + ") m");
  const double sinTheta = (branch == CrankBranch::above ? 1.0 : -1.0) * std::sqrt(1.0 - cosTheta * cosTheta);
  const double theta = std::atan2(sinTheta, cosTheta);
  const double phi = std::atan2(-la * sinTheta, x - la * cosTheta);
  const double sT = std::sin(theta), cT = std::cos(theta), sP = std::sin(phi), cP = std::cos(phi);

  // Φ_(θ,φ) (θ̇, φ̇) = (ẋ, 0); its determinant a b sin(φ − θ) vanishes at the dead centres.
  const double det = la * lb * std::sin(phi - theta);
  if (std::abs(det) < 1e-9 * la * lb)
    throw mechsim::core::SingularityError("crank: dead centre at x = " + std::to_string(x) +
                                          " m (crank and rod aligned); the crank rate is undefined");
  Eigen::Matrix2d A;
  A << -la * sT, -lb * sP, la * cT, lb * cP;
  const Eigen::Vector2d rates = A.inverse() * Eigen::Vector2d(xDot, 0.0);
  // Φ̈ = 0: the same matrix with the centripetal terms moved to the right.
  const Eigen::Vector2d rhs(xDdot + la * cT * rates[0] * rates[0] + lb * cP * rates[1] * rates[1],
                            la * sT * rates[0] * rates[0] + lb * sP * rates[1] * rates[1]);
  const Eigen::Vector2d accelerations = A.inverse() * rhs;
  q << theta, phi, x;
  v << rates, xDot;
  a << accelerations, xDdot;
}

double SliderCrank::forwardKinematics(double theta) const {
  const double la = p_.crankLength, lb = p_.rodLength, h = la * std::sin(theta);
  return la * std::cos(theta) + std::sqrt(lb * lb - h * h);  // b > a: the root is always real
}

void SliderCrank::positionRate(ConstVectorRef, ConstVectorRef v, VectorRef qdot) const { qdot = v; }

void SliderCrank::constraints(ConstVectorRef q, VectorRef phi) const {
  phi[0] = p_.crankLength * std::cos(q[0]) + p_.rodLength * std::cos(q[1]) - q[2];
  phi[1] = p_.crankLength * std::sin(q[0]) + p_.rodLength * std::sin(q[1]);
}

void SliderCrank::constraintJacobians(ConstVectorRef q, Eigen::MatrixXd& phiQ, Eigen::MatrixXd& J) const {
  const double la = p_.crankLength, lb = p_.rodLength;
  phiQ.resize(2, 3);
  phiQ << -la * std::sin(q[0]), -lb * std::sin(q[1]), -1.0, la * std::cos(q[0]), lb * std::cos(q[1]), 0.0;
  J = phiQ;  // G = I: q and v are the same coordinates
}

void SliderCrank::jacobianRateTimesVelocity(ConstVectorRef q, ConstVectorRef v, VectorRef jdotV) const {
  const double la = p_.crankLength, lb = p_.rodLength;
  const double w1 = v[0] * v[0], w2 = v[1] * v[1];
  jdotV[0] = -la * std::cos(q[0]) * w1 - lb * std::cos(q[1]) * w2;
  jdotV[1] = -la * std::sin(q[0]) * w1 - lb * std::sin(q[1]) * w2;
}

}  // namespace slider_crank
