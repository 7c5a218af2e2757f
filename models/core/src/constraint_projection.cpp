#include "mechsim/core/constraint_projection.hpp"

#include <string>

#include "mechsim/core/error.hpp"

namespace mechsim::core {

namespace {

// (A Aᵀ)⁻¹ b for the rows of A: A has full row rank for independent constraints.
Eigen::VectorXd leastNormMultiplier(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const char* what) {
  const Eigen::LDLT<Eigen::MatrixXd> gram(A * A.transpose());
  if (gram.info() != Eigen::Success || !(gram.vectorD().array() > 0.0).all())
    throw SingularityError(std::string("projectOntoConstraints: ") + what + " has lost rank; the state cannot be projected");
  return gram.solve(b);
}

}  // namespace

void projectOntoConstraints(const ConstrainedSystem& system, Eigen::VectorXd& q, Eigen::VectorXd& v) {
  const int nq = system.positionSize(), nv = system.velocitySize(), nc = system.constraintSize();
  if (q.size() != nq || v.size() != nv)
    throw InvalidInputError("projectOntoConstraints: q has size " + std::to_string(q.size()) + " (expected " +
                            std::to_string(nq) + "), v has size " + std::to_string(v.size()) + " (expected " +
                            std::to_string(nv) + ")");
  if (nc == 0) return;
  Eigen::VectorXd phi(nc);
  Eigen::MatrixXd phiQ, J;
  system.constraints(q, phi);
  constexpr int kSteps = 4;
  for (int k = 0; k < kSteps && phi.norm() > 0.0; ++k) {
    system.constraintJacobians(q, phiQ, J);
    const Eigen::VectorXd next = q - phiQ.transpose() * leastNormMultiplier(phiQ, phi, "Φ_q");
    Eigen::VectorXd nextPhi(nc);
    system.constraints(next, nextPhi);
    if (!(nextPhi.norm() < phi.norm())) break;  // at round-off
    q = next;
    phi = nextPhi;
  }
  system.constraintJacobians(q, phiQ, J);
  v -= J.transpose() * leastNormMultiplier(J, J * v, "J");
}

}  // namespace mechsim::core
