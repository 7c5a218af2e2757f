#pragma once
// Central differences for checking analytic derivatives in tests.
//   f'(x) ≈ (f(x+h) − f(x−h)) / 2h,  error ≈ h²/6 |f'''| + ε|f|/h,
// so h ≈ 1e-5..1e-6 gives ~1e-10 relative for smooth kinematics; tests state their tolerance.
#include <Eigen/Core>
#include <algorithm>

namespace mechsim::test {

// d/dt of a vector-valued function of time.
template <class F>
Eigen::VectorXd centralDifference(F&& f, double t, double h = 1e-6) {
  return (f(t + h) - f(t - h)) / (2.0 * h);
}

// Jacobian ∂f/∂x of a vector function of a vector, column by column.
template <class F>
Eigen::MatrixXd centralDifferenceJacobian(F&& f, const Eigen::VectorXd& x, double h = 1e-6) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd J(f0.size(), x.size());
  Eigen::VectorXd xp = x, xm = x;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    xp[j] = x[j] + h;
    xm[j] = x[j] - h;
    J.col(j) = (f(xp) - f(xm)) / (2.0 * h);
    xp[j] = xm[j] = x[j];
  }
  return J;
}

// max |a − b| / max(1, max |b|): a relative error that stays meaningful near zero.
inline double relativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

}  // namespace mechsim::test
