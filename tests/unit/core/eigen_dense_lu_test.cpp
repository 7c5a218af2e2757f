// The Eigen dense LU linear solver behind DaeIntegrator: a hand-solved system through the
// SUNLinearSolver interface, the singular-matrix report IDA relies on to cut the step, and the
// same DAE solution as SUNDIALS' own dense solver.
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>

#include "mechsim/core/dae_integrator.hpp"
#include "mechsim/core/eigen_dense_lu.hpp"

namespace mechsim::core {
namespace {

struct Sundials {
  Sundials() { SUNContext_Create(nullptr, &context); }
  ~Sundials() {
    SUNLinSolFree(solver);
    N_VDestroy(x);
    N_VDestroy(b);
    SUNMatDestroy(A);
    SUNContext_Free(&context);
  }
  SUNContext context = nullptr;
  SUNMatrix A = nullptr;
  N_Vector x = nullptr, b = nullptr;
  SUNLinearSolver solver = nullptr;

  void make(long n) {
    A = SUNDenseMatrix(n, n, context);
    x = N_VNew_Serial(n, context);
    b = N_VNew_Serial(n, context);
    solver = makeEigenDenseLuSolver(n, context);
    ASSERT_NE(solver, nullptr);
    ASSERT_EQ(SUNLinSolInitialize(solver), SUNLS_SUCCESS);
  }
  void set(int i, int j, double v) { SUNDenseMatrix_Data(A)[i + j * SUNDenseMatrix_Rows(A)] = v; }  // column-major
};

TEST(EigenDenseLu, SolvesAHandSolvedSystemThatNeedsPivoting) {
  Sundials s;
  s.make(3);
  // A = [0 2 1; 1 1 0; 2 0 3] (a zero first pivot), b = A (1, −2, 3) = (−1, −1, 11).
  const double a[3][3] = {{0, 2, 1}, {1, 1, 0}, {2, 0, 3}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s.set(i, j, a[i][j]);
  N_VGetArrayPointer(s.b)[0] = -1, N_VGetArrayPointer(s.b)[1] = -1, N_VGetArrayPointer(s.b)[2] = 11;
  EXPECT_EQ(SUNLinSolGetType(s.solver), SUNLINEARSOLVER_DIRECT);
  ASSERT_EQ(SUNLinSolSetup(s.solver, s.A), SUNLS_SUCCESS);
  ASSERT_EQ(SUNLinSolSolve(s.solver, s.A, s.x, s.b, 0.0), SUNLS_SUCCESS);
  const double* x = N_VGetArrayPointer(s.x);
  // Partial pivoting on a 3 × 3 with integer entries: exact up to a few ulps.
  EXPECT_NEAR(x[0], 1.0, 1e-15);
  EXPECT_NEAR(x[1], -2.0, 1e-15);
  EXPECT_NEAR(x[2], 3.0, 1e-15);
}

TEST(EigenDenseLu, ASingularMatrixIsARecoverableFailureNamingItsColumn) {
  Sundials s;
  s.make(2);
  s.set(0, 0, 1.0), s.set(0, 1, 2.0), s.set(1, 0, 2.0), s.set(1, 1, 4.0);  // rank 1
  // SUNLinSol_Dense's convention: a positive flag (recoverable: IDA cuts the step) = column + 1.
  EXPECT_EQ(SUNLinSolSetup(s.solver, s.A), 2);
  EXPECT_EQ(SUNLinSolLastFlag(s.solver), 2);
}

// y0' = −y0, 0 = y1 − 2 y0: both linear solvers reach e^{−t} and agree closely (they differ only
// in rounding of the Newton corrections, far below the tolerance).
TEST(EigenDenseLu, DaeIntegratorGivesTheSameSolutionWithEitherSolver) {
  const auto residual = [](double, ConstVectorRef y, ConstVectorRef yp, VectorRef r) {
    r[0] = yp[0] + y[0];
    r[1] = y[1] - 2.0 * y[0];
  };
  Eigen::Vector2d result[2];
  for (int k = 0; k < 2; ++k) {
    DaeOptions options;
    options.relativeTolerance = 1e-10;
    options.absoluteTolerance = 1e-12;
    options.linearSolver = k == 0 ? DaeLinearSolver::eigenDense : DaeLinearSolver::sundialsDense;
    DaeIntegrator integrator(2, residual, Eigen::Vector2d(1.0, 0.0), options);
    integrator.reinitialize(0.0, Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(-1.0, 0.0));
    integrator.advanceTo(2.0);
    result[k] = integrator.y();
    EXPECT_NEAR(result[k][0], std::exp(-2.0), 1e-9) << k;
  }
  EXPECT_LT((result[0] - result[1]).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace mechsim::core
