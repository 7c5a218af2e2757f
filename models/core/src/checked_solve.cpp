#include "mechsim/core/checked_solve.hpp"

#include <Eigen/LU>
#include <sstream>

#include "mechsim/core/error.hpp"

namespace mechsim::core {

Eigen::VectorXd solveChecked(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, double minRcond,
                             const std::string& what) {
  if (!A.allFinite() || !b.allFinite()) throw InvalidInputError(what + ": non-finite coefficients");
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
  const double rcond = lu.rcond();
  if (!(rcond >= minRcond)) {
    std::ostringstream os;
    os << what << ": singular configuration (reciprocal condition number " << rcond << " < " << minRcond << ")";
    throw SingularityError(os.str());
  }
  return lu.solve(b);
}

}  // namespace mechsim::core
