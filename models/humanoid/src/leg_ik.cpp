#include "mechsim/humanoid/leg_ik.hpp"

#include <cmath>
#include <sstream>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "mechsim/core/error.hpp"
#include "mechsim/core/tree_jacobian.hpp"
#include "mechsim/core/tree_kinematics.hpp"

namespace mechsim::humanoid {

namespace {

std::string legPrefix(Side s) { return std::string("humanoid IK: ") + sideName(s) + " leg: "; }

double wrapToPi(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

}  // namespace

LegIk::LegIk(const HumanoidModel& model) : model_(model), data_(model.tree()), J_(6, kNv) {}

Eigen::Vector3d LegIk::ankleCentre(const FrameMotion& foot, Side s) const {
  if (model_.parameters().ikFootPoint == FootPoint::ankle) return foot.position;
  const Eigen::Matrix3d Q12 = foot.Q * core::Ry(-model_.toeLockValue(s));
  return foot.position - Q12 * model_.toeCgOffset(s);
}

std::string LegIk::legAngles(const IkTarget& t, Side s, Eigen::VectorXd& q) const {
  const double L1 = model_.thighLength(), L2 = model_.shankLength(), eps = model_.parameters().ikSingularTol;
  const Eigen::Matrix3d& Qc = t.pelvis.Q;
  const Eigen::Vector3d A = ankleCentre(t.foot[static_cast<int>(s)], s);
  const Eigen::Vector3d H = t.pelvis.position + Qc * model_.hipOffset(s);
  const Eigen::Vector3d d = Qc.transpose() * (A - H);
  const double D = d.norm();
  const double c76 = (D * D - L1 * L1 - L2 * L2) / (2.0 * L1 * L2);
  if (std::abs(c76) > 1.0 + 1e-12) {
    std::ostringstream os;
    os.precision(6);
    if (c76 > 0)
      os << legPrefix(s) << "out of reach (D = " << D << " m > L1 + L2 = " << L1 + L2 << " m)";
    else
      os << legPrefix(s) << "target too close (D = " << D << " m < L1 - L2 = " << L1 - L2 << " m)";
    throw core::UnreachableError(os.str());
  }
  const double t76 = std::acos(std::clamp(c76, -1.0, 1.0));
  const Eigen::Vector3d v(-L2 * std::sin(t76), 0.0, -L1 - L2 * std::cos(t76));
  if (std::abs(d.y()) > std::abs(v.z())) {
    std::ostringstream os;
    os << legPrefix(s) << "hip roll out of range (|d_y| = " << std::abs(d.y()) << " m > |v_z| = " << std::abs(v.z())
       << " m)";
    throw core::UnreachableError(os.str());
  }
  const double t54 = std::asin(-d.y() / v.z());
  const double t32 = wrapToPi(std::atan2(d.x(), d.z()) - std::atan2(v.x(), std::cos(t54) * v.z()));
  const Eigen::Matrix3d Q7 = Qc * core::Ry(t32) * core::Rx(t54) * core::Ry(t76);
  const Eigen::Matrix3d Q12 = t.foot[static_cast<int>(s)].Q * core::Ry(-model_.toeLockValue(s));
  const Eigen::Matrix3d R = Q7.transpose() * Q12;
  const double t109 = std::asin(std::clamp(-R(1, 2), -1.0, 1.0));
  const double t98 = std::atan2(R(0, 2), R(2, 2));
  const double t1211 = std::atan2(R(1, 0), R(1, 1));
  const int v0 = model_.leg(s).v0, q0 = v0 + 1;  // q has one more entry (the quaternion) than ν
  q.segment<7>(q0) << t32, t54, t76, t98, t109, t1211, model_.toeLockValue(s);

  std::ostringstream os;
  os.precision(2);
  os << std::scientific;
  if (std::abs(std::sin(t76)) < eps)
    os << legPrefix(s) << "knee singular (|sin θ_76| = " << std::abs(std::sin(t76)) << " < " << eps << ")";
  else if (std::abs(std::cos(t54)) < eps)
    os << legPrefix(s) << "hip-roll gimbal (|cos θ_54| = " << std::abs(std::cos(t54)) << " < " << eps << ")";
  else if (std::abs(std::cos(t109)) < eps)
    os << legPrefix(s) << "ankle gimbal (|cos θ_109| = " << std::abs(std::cos(t109)) << " < " << eps << ")";
  return os.str();
}

void LegIk::solve(const IkTarget& t, IkLevel level, Eigen::VectorXd& q, Eigen::VectorXd& v, Eigen::VectorXd& a,
                  std::string* warning) {
  q.setZero(kNq);
  const Eigen::Quaterniond qc(t.pelvis.Q);
  q.head<4>() << qc.w(), qc.x(), qc.y(), qc.z();
  if (q[0] < 0) q.head<4>() = -q.head<4>();
  q.segment<3>(4) = t.pelvis.position;
  q.tail<8>() = t.upperQ;
  std::string singular[2];
  for (Side s : {Side::left, Side::right}) singular[static_cast<int>(s)] = legAngles(t, s, q);
  if (warning) *warning = singular[0].empty() ? singular[1] : singular[0];
  if (level == IkLevel::position) return;
  for (const auto& m : singular)
    if (!m.empty()) throw core::SingularityError(m);

  v.setZero(kNv);
  v.head<3>() = t.pelvis.omega;
  v.segment<3>(3) = t.pelvis.velocity;
  v.tail<8>() = t.upperV;
  core::forwardKinematics(model_.tree(), data_, q);
  Eigen::Vector3d Apos[2];
  Eigen::Matrix<double, 6, 6> Jleg[2];
  Eigen::Matrix<double, 6, 1> vA[2];
  for (Side s : {Side::left, Side::right}) {
    const int i = static_cast<int>(s);
    const LegBodies& leg = model_.leg(s);
    const FrameMotion& f = t.foot[i];
    Apos[i] = data_.p[static_cast<std::size_t>(leg.ankleGhost)];
    core::pointJacobian(model_.tree(), data_, leg.toes, Apos[i], J_);
    Jleg[i] = J_.middleCols<6>(leg.v0);
    vA[i] << f.omega, f.velocity + f.omega.cross(Apos[i] - f.position);  // exact when the point is A
    const Eigen::Matrix<double, 6, 1> rhs = vA[i] - J_.leftCols<6>() * v.head<6>();
    v.segment<6>(leg.v0) = Jleg[i].partialPivLu().solve(rhs);
  }
  if (level == IkLevel::velocity) return;

  a.setZero(kNv);
  a.head<3>() = t.pelvis.alpha;
  a.segment<3>(3) = t.pelvis.acceleration;
  a.tail<8>() = t.upperA;
  core::forwardKinematics(model_.tree(), data_, q, v, a);  // leg θ̈ = 0: the bias b of humanoid.md §8.3
  for (Side s : {Side::left, Side::right}) {
    const int i = static_cast<int>(s);
    const LegBodies& leg = model_.leg(s);
    const FrameMotion& f = t.foot[i];
    const Eigen::Vector3d r = Apos[i] - f.position;
    Eigen::Matrix<double, 6, 1> aA;
    aA << f.alpha, f.acceleration + f.alpha.cross(r) + f.omega.cross(f.omega.cross(r));
    const Eigen::Matrix<double, 6, 1> rhs = aA - core::pointAcceleration(data_, leg.toes, Apos[i]);
    a.segment<6>(leg.v0) = Jleg[i].partialPivLu().solve(rhs);
  }
}

}  // namespace mechsim::humanoid
