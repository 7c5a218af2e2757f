#include "mechsim/core/saddle_point.hpp"

#include "mechsim/core/error.hpp"

namespace mechsim::core {

void SaddlePointFactorization::factor(const Eigen::MatrixXd& M, const Eigen::MatrixXd& J) {
  if (M.rows() != M.cols() || J.cols() != M.rows())
    throw InvalidInputError("SaddlePointFactorization: M must be nv x nv and J nc x nv");
  const auto nv = M.rows(), nc = J.rows();
  J_ = J;
  mass_.compute(M);
  if (mass_.info() == Eigen::Success) {
    MinvJt_ = mass_.solve(J.transpose());
    schur_.compute(J * MinvJt_);
    constexpr double kIllConditioned = 1e-12;  // dependent constraints: S (nearly) singular
    schurComplement_ = schur_.info() == Eigen::Success && (nc == 0 || schur_.rcond() > kIllConditioned);
    if (schurComplement_) return;
  }
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nv + nc, nv + nc);
  K.topLeftCorner(nv, nv) = M;
  K.topRightCorner(nv, nc) = -J.transpose();
  K.bottomLeftCorner(nc, nv) = J;
  schurComplement_ = false;
  saddle_.compute(K);
}

Eigen::VectorXd SaddlePointFactorization::solve(const Eigen::VectorXd& rhs) const {
  const auto nv = J_.cols(), nc = J_.rows();
  if (rhs.size() != nv + nc) throw InvalidInputError("SaddlePointFactorization::solve: rhs needs nv + nc entries");
  if (!schurComplement_) return saddle_.solve(rhs);
  const Eigen::VectorXd Minva = mass_.solve(rhs.head(nv));
  Eigen::VectorXd x(nv + nc);
  x.tail(nc) = schur_.solve(rhs.tail(nc) - J_ * Minva);
  x.head(nv) = Minva + MinvJt_ * x.tail(nc);
  return x;
}

}  // namespace mechsim::core
