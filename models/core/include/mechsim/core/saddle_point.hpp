#pragma once
// The saddle-point (KKT) system of a constrained mechanism,
//   [M −Jᵀ; J 0] (x, λ) = (a, b),
// factorised once and solved for several right-hand sides. M is symmetric positive definite for a
// mechanism with mass in every body and S = J M⁻¹ Jᵀ for independent constraints: then by the
// Schur complement (M x = a + Jᵀ λ, S λ = b − J M⁻¹ a), two Cholesky factorisations of sizes nv
// and nc instead of a pivoting LU of the whole matrix; otherwise (a massless body, dependent
// constraints) by a full-pivoting LU of the saddle-point matrix itself.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

namespace mechsim::core {

class SaddlePointFactorization {
 public:
  void factor(const Eigen::MatrixXd& M, const Eigen::MatrixXd& J);
  // (x, λ) for rhs = (a, b), sizes nv + nc.
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs) const;

 private:
  bool schurComplement_ = false;
  Eigen::LLT<Eigen::MatrixXd> mass_, schur_;
  Eigen::MatrixXd J_, MinvJt_;
  Eigen::FullPivLU<Eigen::MatrixXd> saddle_;
};

}  // namespace mechsim::core
