#include "mechsim/rus6/joint_space.hpp"

#include <cmath>
#include <string>

#include "mechsim/core/rotations.hpp"

namespace mechsim::rus6 {

Eigen::VectorXd jointVector(const IkSolution& ik, int level) {
  Eigen::VectorXd x(kJointCoordinates);
  for (int i = 0; i < kLegs; ++i) {
    const LegSolution& l = ik.legs[i];
    x.segment<3>(6 * i) = level == 0 ? l.k.theta : level == 1 ? l.k.thetaDot : l.k.thetaDdot;
    x.segment<3>(6 * i + 3) = level == 0 ? l.sJoint.angles : level == 1 ? l.sJoint.rates : l.sJoint.accelerations;
  }
  return x;
}

namespace {

void requireJointVector(const Eigen::VectorXd& x, const char* what) {
  if (x.size() != kJointCoordinates)
    throw core::InvalidInputError(std::string("rus6: ") + what + " must have 36 entries (θ5, θ7, θ8, θ10, θ11, θ12 "
                                  "per leg), got " + std::to_string(x.size()));
  if (!x.allFinite()) throw core::InvalidInputError(std::string("rus6: non-finite ") + what);
}

// [e3, n1, n2] of the S-joint ZXZ angles (rus6.md §5.6) and its rate term Ė θ̇.
Eigen::Matrix3d sJointRateMatrix(const Eigen::Vector3d& s) {
  Eigen::Matrix3d E;
  E << Eigen::Vector3d::UnitZ(), core::Rz(s[0]).col(0), core::Rz(s[0]) * core::Rx(s[1]).col(2);
  return E;
}

}  // namespace

PlatformMotion platformFromJoints(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                  const Eigen::VectorXd& a) {
  requireJointVector(q, "joint positions");
  if (v.size()) requireJointVector(v, "joint rates");
  if (a.size()) requireJointVector(a, "joint accelerations");
  int chain = 0;  // the leg through which the platform is reached
  for (int i = 0; i < kLegs; ++i)
    if (std::sin(q[6 * i + 4]) >= model.parameters().eps.epsS) {
      chain = i;
      break;
    }
  LegKinematics k;
  setLegPosition(model, chain, q.segment<3>(6 * chain), k);
  const Eigen::Vector3d s = q.segment<3>(6 * chain + 3);
  PlatformMotion m;
  // Q8ᵀ Qp Rz(δ13) = Rz(θ10) Rx(θ11) Rz(θ12).
  m.Q = k.Q8 * core::Rz(s[0]) * core::Rx(s[1]) * core::Rz(s[2]) * model.leg(chain).Rz13.transpose();
  const Eigen::Vector3d rho = m.Q * model.leg(chain).s;
  m.r = k.S - rho;
  if (!v.size()) return m;
  setLegVelocity(v.segment<3>(6 * chain), k);
  const Eigen::Matrix3d E = sJointRateMatrix(s);
  const Eigen::Vector3d sd = v.segment<3>(6 * chain + 3);
  const Eigen::Vector3d relative = k.Q8 * (E * sd);  // ω_p − ω3
  m.omega = k.omega3 + relative;
  m.v = k.Sdot - m.omega.cross(rho);
  if (!a.size()) return m;
  setLegAcceleration(a.segment<3>(6 * chain), k);
  const Eigen::Vector3d sdd = a.segment<3>(6 * chain + 3);
  const Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ(), n1 = E.col(1), n2 = E.col(2);
  const Eigen::Vector3d relativeRate8 =
      E * sdd + sd[0] * sd[1] * e3.cross(n1) + sd[2] * (sd[0] * e3 + sd[1] * n1).cross(n2);
  m.alpha = k.alpha3 + k.omega3.cross(relative) + k.Q8 * relativeRate8;
  m.a = k.Sddot - m.alpha.cross(rho) - m.omega.cross(m.omega.cross(rho));
  return m;
}

Branch branchOfJoints(const Model& model, const Eigen::VectorXd& q) {
  requireJointVector(q, "joint positions");
  Branch b;
  LegKinematics k;
  for (int i = 0; i < kLegs; ++i) {
    setLegPosition(model, i, q.segment<3>(6 * i), k);
    b[i] = branchSign(k);
  }
  return b;
}

TaskVectors taskFromPlatform(const PlatformMotion& m, IkLevel level, double lockTolerance) {
  TaskVectors t;
  const Eigen::Matrix3d& R = m.Q;
  t.pose.head<3>() = m.r;
  t.rates.head<3>() = m.v;
  t.accelerations.head<3>() = m.a;
  const double sinTheta = std::hypot(R(0, 2), R(1, 2));
  t.gimbalLock = sinTheta < lockTolerance;
  Eigen::Vector3d zyz;
  if (t.gimbalLock) {
    zyz = {std::atan2(R(1, 0), R(0, 0)), R(2, 2) > 0 ? 0.0 : M_PI, 0.0};
  } else {
    zyz = core::matrixToZyz(R, lockTolerance);
  }
  t.pose.tail<3>() = zyz;
  if (level == IkLevel::position) return t;
  if (t.gimbalLock) {
    const Eigen::Vector3d ny = core::Rz(zyz[0]).col(1);
    t.rates.tail<3>() << m.omega.z(), m.omega.dot(ny), 0.0;
    if (level == IkLevel::acceleration) t.accelerations.tail<3>() << m.alpha.z(), m.alpha.dot(ny), 0.0;
    return t;
  }
  const Eigen::Vector3d rates = core::angularVelocityToZyzRates(zyz, m.omega, lockTolerance);
  t.rates.tail<3>() = rates;
  if (level == IkLevel::acceleration)
    t.accelerations.tail<3>() = core::angularAccelerationToZyzAccelerations(zyz, rates, m.alpha, lockTolerance);
  return t;
}

}  // namespace mechsim::rus6
