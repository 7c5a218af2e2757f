// Slider-crank dynamics from the Lagrangian of two uniform bars and a point-mass slider:
//
//   M(q) = [ m1 a²/3 + m2 a²    k cos(θ−φ)   0  ]     k = m2 a b / 2
//          [ k cos(θ−φ)         m2 b²/3      0  ]
//          [ 0                  0            m3 ]
//   h(q, v) = ( k sin(θ−φ) φ̇²,  −k sin(θ−φ) θ̇²,  0 )
//   V(q) = g ( m1 a/2 sin θ + m2 (a sin θ + b/2 sin φ) )
//
//   M v̇ + h + ∂V/∂q = (τ, 0, F) + Jᵀ λ,  λ = force of the slider on the rod at B.
#include <Eigen/LU>
#include <cmath>

#include "slider_crank.hpp"

namespace slider_crank {

using mechsim::core::ConstVectorRef;
using mechsim::core::VectorRef;

void SliderCrank::massMatrix(ConstVectorRef q, Eigen::MatrixXd& M) const {
  const double la = p_.crankLength, lb = p_.rodLength, m1 = p_.crankMass, m2 = p_.rodMass;
  const double coupling = 0.5 * m2 * la * lb * std::cos(q[0] - q[1]);
  M.setZero(3, 3);
  M(0, 0) = m1 * la * la / 3.0 + m2 * la * la;
  M(0, 1) = M(1, 0) = coupling;
  M(1, 1) = m2 * lb * lb / 3.0;
  M(2, 2) = p_.sliderMass;
}

Eigen::Vector3d SliderCrank::bias(ConstVectorRef q, ConstVectorRef v) const {
  const double la = p_.crankLength, lb = p_.rodLength, m1 = p_.crankMass, m2 = p_.rodMass, g = p_.gravity;
  const double k = 0.5 * m2 * la * lb, s = std::sin(q[0] - q[1]);
  return {k * s * v[1] * v[1] + g * (0.5 * m1 + m2) * la * std::cos(q[0]),
          -k * s * v[0] * v[0] + g * 0.5 * m2 * lb * std::cos(q[1]), 0.0};
}

void SliderCrank::motionResidual(double, ConstVectorRef q, ConstVectorRef v, ConstVectorRef vdot, ConstVectorRef u,
                                 VectorRef r) const {
  Eigen::MatrixXd M;
  massMatrix(q, M);
  r = M * vdot + bias(q, v);
  r[0] -= u[0];
  r[2] -= u[1];
}

double SliderCrank::energy(ConstVectorRef q, ConstVectorRef v) const {
  Eigen::MatrixXd M;
  massMatrix(q, M);
  const double la = p_.crankLength, lb = p_.rodLength;
  const double potential = p_.gravity * (0.5 * p_.crankMass * la * std::sin(q[0]) +
                                         p_.rodMass * (la * std::sin(q[0]) + 0.5 * lb * std::sin(q[1])));
  return 0.5 * v.dot(M * v) + potential;
}

void SliderCrank::inverseDynamics(const Eigen::Vector3d& q, const Eigen::Vector3d& v, const Eigen::Vector3d& a,
                                  double force, double& torque, Eigen::Vector2d& pinForce) const {
  Eigen::MatrixXd M, phiQ, J;
  massMatrix(q, M);
  constraintJacobians(q, phiQ, J);
  Eigen::Vector3d rhs = M * a + bias(q, v);
  rhs[2] -= force;
  // Unknowns (τ, λ): [e1 | Jᵀ] (τ, λ) = M a + h + ∂V/∂q − F e3; its determinant is b cos φ ≠ 0 for b > a.
  Eigen::Matrix3d A;
  A.col(0) = Eigen::Vector3d::UnitX();
  A.rightCols<2>() = J.transpose();
  const Eigen::Vector3d x = A.partialPivLu().solve(rhs);
  torque = x[0];
  pinForce = x.tail<2>();
}

}  // namespace slider_crank
