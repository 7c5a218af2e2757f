#include "mechsim/rrrur3/inverse_dynamics.hpp"

namespace mechsim::rrrur3 {

const NewtonEulerSolution& inverseDynamics(const Model& model, NewtonEulerSolver& solver, const JointVector& q,
                                           const JointVector& qd, const JointVector& qdd, const Vector6d& fe) {
  return solver.solve(model, computeLoads(model, q, qd, qdd, fe));
}

const NewtonEulerSolution& statics(const Model& model, NewtonEulerSolver& solver, const JointVector& q,
                                   const Vector6d& fe) {
  return inverseDynamics(model, solver, q, JointVector::Zero(), JointVector::Zero(), fe);
}

}  // namespace mechsim::rrrur3
