#pragma once
// Dense linear solves that refuse near-singular systems instead of returning garbage.
#include <Eigen/Core>
#include <string>

namespace mechsim::core {

// Solves A x = b by LU with partial pivoting after checking the reciprocal condition estimate
// against minRcond; throws SingularityError naming `what` (and the estimate) otherwise.
Eigen::VectorXd solveChecked(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, double minRcond,
                             const std::string& what);

}  // namespace mechsim::core
