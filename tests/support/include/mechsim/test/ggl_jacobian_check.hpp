#pragma once
// The GGL Newton matrix J = ∂F/∂y + cj ∂F/∂y' of core::GglDae by central differences of its
// residual over every column (the multiplier columns included), to check GglDae::jacobian:
// column j perturbs y_j by ±h and y'_j by ±cj h together. Error ≈ h² |F'''| + ε|F|/h.
#include <Eigen/Core>

namespace mechsim::test {

template <class Dae>
Eigen::MatrixXd gglJacobianByCentralDifferences(const Dae& dae, double t, double cj, const Eigen::VectorXd& y,
                                                const Eigen::VectorXd& yp, const Eigen::VectorXd& u,
                                                double h = 1e-6) {
  const Eigen::Index n = y.size();
  Eigen::MatrixXd J(n, n);
  Eigen::VectorXd rp(n), rm(n), yPlus = y, yMinus = y, ypPlus = yp, ypMinus = yp;
  for (Eigen::Index j = 0; j < n; ++j) {
    yPlus[j] += h, yMinus[j] -= h, ypPlus[j] += cj * h, ypMinus[j] -= cj * h;
    dae.residual(t, yPlus, ypPlus, u, rp);
    dae.residual(t, yMinus, ypMinus, u, rm);
    J.col(j) = (rp - rm) / (2.0 * h);
    yPlus[j] = yMinus[j] = y[j];
    ypPlus[j] = ypMinus[j] = yp[j];
  }
  return J;
}

}  // namespace mechsim::test
