#pragma once
// A planar pendulum in Cartesian coordinates as a core::ConstrainedSystem, the smallest system with
// a constraint: q = v = (x, y), y up, pivot at the origin. Φ = ½ (x² + y² − L²), so Φ_q = J = (x, y)
// and J̇ v = |v|². massMatrix and jacobianRateTimesVelocity keep the base-class defaults, so that
// a test using it also exercises them.
#include "mechsim/core/ggl_dae.hpp"

namespace mechsim::test {

class CartesianPendulum : public core::ConstrainedSystem {
 public:
  CartesianPendulum(double mass, double length, double gravity) : m_(mass), L_(length), g_(gravity) {}
  int positionSize() const override { return 2; }
  int velocitySize() const override { return 2; }
  int constraintSize() const override { return 1; }
  int inputSize() const override { return 0; }
  void positionRate(core::ConstVectorRef, core::ConstVectorRef v, core::VectorRef qdot) const override { qdot = v; }
  void constraints(core::ConstVectorRef q, core::VectorRef phi) const override {
    phi[0] = 0.5 * (q.squaredNorm() - L_ * L_);
  }
  void constraintJacobians(core::ConstVectorRef q, Eigen::MatrixXd& phiQ, Eigen::MatrixXd& J) const override {
    phiQ = q.transpose();
    J = phiQ;
  }
  void motionResidual(double, core::ConstVectorRef, core::ConstVectorRef, core::ConstVectorRef vdot,
                      core::ConstVectorRef, core::VectorRef r) const override {
    r = m_ * vdot;
    r[1] += m_ * g_;
  }
  double energy(core::ConstVectorRef q, core::ConstVectorRef v) const override {
    return 0.5 * m_ * v.squaredNorm() + m_ * g_ * q[1];
  }

  double m_, L_, g_;
};

}  // namespace mechsim::test
