#include "mechsim/rus6/inverse_kinematics.hpp"

#include <cmath>
#include <sstream>

#include "mechsim/core/rotations.hpp"

namespace mechsim::rus6 {

namespace {

std::string legName(int i) { return "leg " + std::to_string(i + 1); }

void requireFinite(const Eigen::Vector3d& x, int i, const char* what) {
  if (!x.allFinite())
    throw core::InvalidInputError("rus6 inverse kinematics, " + legName(i) + ": non-finite " + what);
}

// θ̇ (or θ̈) from the closed form of J x = rhs (rus6.md §5.4), J with columns x4 × (S − A), x4 × b, z8 × b.
Eigen::Vector3d solveLegJacobian(const LegKinematics& k, double d9, const Eigen::Vector3d& rhs) {
  Eigen::Vector3d x;
  x[0] = k.b.dot(rhs) / k.D;
  const Eigen::Vector3d w = rhs - x[0] * k.J.col(0);
  const double cos8 = std::cos(k.theta[2]);
  x[2] = -k.x8.dot(w) / d9;
  x[1] = k.z8.dot(w) / (d9 * cos8);
  return x;
}

void requireNotDeadCentre(const LegSolution& leg, int i, const char* what) {
  if (leg.deadCentre)
    throw SingularLegsError(legName(i) + ": crank dead-centre, " + what + " undefined", {i + 1});
}

}  // namespace

Branch assemblyBranch(AssemblyMode mode) {
  const int s = mode == AssemblyMode::A ? 1 : -1;
  return {s, -s, s, -s, s, -s};
}

int branchSign(const LegKinematics& k) { return k.x4.dot((k.S - k.A).cross(k.B - k.A)) >= 0 ? 1 : -1; }

void solveLegPosition(const Model& model, int i, const Eigen::Vector3d& S, int sigma, LegSolution& leg) {
  requireFinite(S, i, "S centre");
  if (sigma != 1 && sigma != -1)
    throw core::InvalidInputError("rus6 inverse kinematics, " + legName(i) + ": branch sigma must be +1 or -1, got " +
                                  std::to_string(sigma));
  const LegConstants& c = model.leg(i);
  const Thresholds& eps = model.parameters().eps;
  // rus6.md §5.2: v_y cos θ5 + v_z sin θ5 = K in the motor frame.
  const Eigen::Vector3d v = c.Q4.transpose() * (S - c.A);
  const double K = (v.squaredNorm() + c.d6 * c.d6 - c.d9 * c.d9) / (2.0 * c.d6);
  const double nu = std::hypot(v.y(), v.z());
  const double ratio = std::abs(K) / nu;
  if (nu < eps.epsK * c.d6 || ratio > 1.0 + eps.epsK) {
    std::ostringstream os;
    os.precision(6);
    os << legName(i) << ": S_" << i + 1 << " out of reach of crank+rod (|K|/nu = " << ratio << ")";
    throw UnreachableLegsError(os.str(), {i + 1});
  }
  const double theta5 =
      std::atan2(v.z(), v.y()) + sigma * std::acos(std::max(-1.0, std::min(1.0, K / nu)));
  const Eigen::Vector3d B = c.A + c.d6 * c.Q4 * Eigen::Vector3d(0, std::cos(theta5), std::sin(theta5));
  const Eigen::Matrix3d Q5 = c.Q4 * core::Rx(theta5);
  const Eigen::Vector3d u = Q5.transpose() * (S - B) / c.d9;  // (−sin θ8, cos θ8 cos θ7, cos θ8 sin θ7)
  if (std::hypot(u.y(), u.z()) < eps.epsU)
    throw SingularLegsError(legName(i) + ": U joint singular, rod parallel to R axis", {i + 1});
  const Eigen::Vector3d theta(std::remainder(theta5, 2.0 * M_PI), std::atan2(u.z(), u.y()),
                              std::asin(std::max(-1.0, std::min(1.0, -u.x()))));
  setLegPosition(model, i, theta, leg.k);
  leg.sigma = sigma;
  leg.deadCentre = std::abs(leg.k.D) < eps.epsD * c.d6 * c.d9;
}

void solveLegVelocity(const Model& model, int i, const Eigen::Vector3d& Sdot, LegSolution& leg) {
  requireFinite(Sdot, i, "S-centre velocity");
  requireNotDeadCentre(leg, i, "theta5 rate");
  setLegVelocity(solveLegJacobian(leg.k, model.leg(i).d9, Sdot), leg.k);
}

void solveLegAcceleration(const Model& model, int i, const Eigen::Vector3d& Sddot, LegSolution& leg) {
  requireFinite(Sddot, i, "S-centre acceleration");
  requireNotDeadCentre(leg, i, "theta5 acceleration");
  setLegAcceleration(solveLegJacobian(leg.k, model.leg(i).d9, Sddot - leg.k.c), leg.k);
}

void solveSJoint(const Model& model, int i, const PlatformMotion& platform, IkLevel level, LegSolution& leg) {
  SJointAngles& s = leg.sJoint;
  const LegKinematics& k = leg.k;
  const Eigen::Matrix3d Rs = k.Q8.transpose() * platform.Q * model.leg(i).Rz13;  // = Rz(θ10) Rx(θ11) Rz(θ12)
  const double c11 = std::max(-1.0, std::min(1.0, Rs(2, 2)));
  s.angles[1] = std::acos(c11);
  s.degenerate = std::sin(s.angles[1]) < model.parameters().eps.epsS;
  if (s.degenerate) {
    s.angles[0] = std::atan2(Rs(1, 0), Rs(0, 0));
    s.angles[2] = 0.0;
    s.rates.setConstant(NAN);
    s.accelerations.setConstant(NAN);
    return;
  }
  s.angles[0] = std::atan2(Rs(0, 2), -Rs(1, 2));
  s.angles[2] = std::atan2(Rs(2, 0), Rs(2, 1));
  if (level == IkLevel::position) return;
  const Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d n1 = core::Rz(s.angles[0]).col(0);
  const Eigen::Vector3d n2 = core::Rz(s.angles[0]) * core::Rx(s.angles[1]).col(2);
  Eigen::Matrix3d E;
  E << e3, n1, n2;
  const Eigen::Matrix3d Einv = E.inverse();  // det = sin θ11 ≥ ε_S here
  const Eigen::Vector3d relative = platform.omega - k.omega3;
  s.rates = Einv * (k.Q8.transpose() * relative);
  if (level == IkLevel::velocity) return;
  const Eigen::Vector3d& r = s.rates;
  s.accelerations = Einv * (k.Q8.transpose() * (platform.alpha - k.alpha3 - k.omega3.cross(relative)) -
                            r[0] * r[1] * e3.cross(n1) - r[2] * (r[0] * e3 + r[1] * n1).cross(n2));
}

void inverseKinematics(const Model& model, const PlatformMotion& platform, const Branch& branch, IkLevel level,
                       IkSolution& solution) {
  if (!platform.r.allFinite() || !platform.Q.allFinite() || !platform.v.allFinite() ||
      !platform.omega.allFinite() || !platform.a.allFinite() || !platform.alpha.allFinite())
    throw core::InvalidInputError("rus6 inverse kinematics: non-finite platform motion");
  solution.platform = platform;
  solution.level = level;
  solution.warnings.clear();
  std::vector<int> unreachable, singular;
  std::string message;
  auto record = [&](std::vector<int>& list, int i, const std::exception& e) {
    list.push_back(i + 1);
    message += (message.empty() ? "" : "; ") + std::string(e.what());
  };
  for (int i = 0; i < kLegs; ++i) {
    LegSolution& leg = solution.legs[i];
    const PlatformPoint point = platformPoint(model.leg(i), platform);
    try {
      solveLegPosition(model, i, point.S, branch[i], leg);
      if (level >= IkLevel::velocity) solveLegVelocity(model, i, point.Sdot, leg);
      if (level >= IkLevel::acceleration) solveLegAcceleration(model, i, point.Sddot, leg);
      solveSJoint(model, i, platform, level, leg);
    } catch (const UnreachableLegsError& e) {
      record(unreachable, i, e);
      continue;
    } catch (const SingularLegsError& e) {
      record(singular, i, e);
      continue;
    }
    if (leg.deadCentre) solution.warnings.push_back(legName(i) + ": crank dead-centre, theta5 rate undefined");
    if (leg.sJoint.degenerate)
      solution.warnings.push_back(legName(i) + ": S-joint ZXZ angles degenerate (sin theta11 < eps_S)");
  }
  if (!unreachable.empty())
    throw UnreachableLegsError("rus6 inverse kinematics: " + message, unreachable);
  if (!singular.empty()) throw SingularLegsError("rus6 inverse kinematics: " + message, singular);
}

}  // namespace mechsim::rus6
