#include "mechsim/rrrur3/chain_kinematics.hpp"

#include "mechsim/core/rotations.hpp"

namespace mechsim::rrrur3 {

const Eigen::Matrix3d& ChainFrames::linkRotation(int b) const {
  switch (b) {
    case 0: return R5;
    case 1: return R7;
    case 2: return R9;
    default: return R12;
  }
}

ChainFrames chainFrames(const ChainGeometry& g, const Vector6d& q) {
  using core::Rx;
  using core::Rz;
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY();
  ChainFrames f;
  f.O4 = g.O4;
  f.R5 = g.R4 * Rz(q[0]);
  f.O6 = f.O4 + g.h65 * f.R5 * y;
  f.R7 = f.R5 * Rx(q[1]);
  f.O8 = f.O6 + g.h87 * f.R7 * y;
  f.R9 = f.R7 * Rx(q[2]);
  f.O10 = f.O8 + g.h109 * f.R9 * y;
  f.R11 = f.R9 * Rx(q[3]);
  f.R12 = f.R11 * Rz(q[4]);
  f.O13 = f.O10 + g.h1312 * f.R12 * y;
  f.R14 = f.R12 * Rz(q[5]);
  f.P = f.O13 + g.h1514 * f.R14 * y;
  f.R17 = f.R14 * g.R17in14;
  f.axis = {f.R5.col(2), f.R5.col(0), f.R7.col(0), f.R9.col(0), f.R11.col(2), f.R12.col(2)};
  f.point = {f.O4, f.O6, f.O8, f.O10, f.O10, f.O13};
  return f;
}

Matrix6d chainJacobian(const ChainFrames& f) {
  Matrix6d J;
  for (int j = 0; j < kChainJoints; ++j) {
    J.block<3, 1>(0, j) = f.axis[j].cross(f.P - f.point[j]);
    J.block<3, 1>(3, j) = f.axis[j];
  }
  return J;
}

Eigen::Vector3d ChainMotion::velocity(const ChainFrames& f, int j, const Eigen::Vector3d& x) const {
  return pointVelocity[j] + omega[j].cross(x - f.point[j]);
}

Eigen::Vector3d ChainMotion::acceleration(const ChainFrames& f, int j, const Eigen::Vector3d& x) const {
  const Eigen::Vector3d r = x - f.point[j];
  return pointAcceleration[j] + alpha[j].cross(r) + omega[j].cross(omega[j].cross(r));
}

ChainMotion chainMotion(const ChainFrames& f, const Vector6d& qd, const Vector6d& qdd) {
  ChainMotion m;
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero();  // of the proximal body
  Eigen::Vector3d v = Eigen::Vector3d::Zero(), ap = Eigen::Vector3d::Zero();  // of o_j (o_1 is fixed)
  for (int j = 0; j < kChainJoints; ++j) {
    if (j > 0) {  // o_j is fixed to the body distal to joint j − 1
      const Eigen::Vector3d d = f.point[j] - f.point[j - 1];
      v += w.cross(d);
      ap += a.cross(d) + w.cross(w.cross(d));
    }
    const Eigen::Vector3d spin = qd[j] * f.axis[j];
    a += qdd[j] * f.axis[j] + w.cross(spin);
    w += spin;
    m.omega[j] = w;
    m.alpha[j] = a;
    m.pointVelocity[j] = v;
    m.pointAcceleration[j] = ap;
  }
  return m;
}

Vector6d chainBiasAcceleration(const ChainFrames& f, const Vector6d& qd) {
  const ChainMotion m = chainMotion(f, qd, Vector6d::Zero());
  Vector6d b;
  b << m.acceleration(f, kPlatformJoint, f.P), m.alpha[kPlatformJoint];
  return b;
}

}  // namespace mechsim::rrrur3
