#pragma once
// Inverse dynamics of the closed mechanism by the 78×78 Newton–Euler system with inertial terms
// (rrrur3.md §7); statics is the same code path with zero rates, so the two agree bit for bit at rest.
#include "mechsim/rrrur3/newton_euler.hpp"

namespace mechsim::rrrur3 {

// q, q̇, q̈ must be an IK solution (the platform motion is taken from chain 1's tip).
const NewtonEulerSolution& inverseDynamics(const Model& model, NewtonEulerSolver& solver, const JointVector& q,
                                           const JointVector& qd, const JointVector& qdd, const Vector6d& fe);
const NewtonEulerSolution& statics(const Model& model, NewtonEulerSolver& solver, const JointVector& q,
                                   const Vector6d& fe);

}  // namespace mechsim::rrrur3
