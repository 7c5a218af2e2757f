#pragma once
// A SUNDIALS linear solver (SUNLinearSolver, type DIRECT) that factors IDA's dense Newton matrix
// with Eigen's PartialPivLU: the same algorithm as SUNDIALS' own SUNLinSol_Dense (LU with partial
// pivoting), blocked and vectorised, so several times faster at the sizes of the mechanisms
// (n = 60–90; tests/bench/core measures both side by side). The matrix stays a SUNDIALS dense
// matrix, column-major with leading dimension = rows as Eigen's, so IDA's own difference-quotient
// Jacobian still fills it.
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace mechsim::core {

// Owns its factorisation; free with SUNLinSolFree. n is the matrix size. Returns nullptr if SUNDIALS
// cannot allocate the object.
SUNLinearSolver makeEigenDenseLuSolver(long n, SUNContext context);

}  // namespace mechsim::core
