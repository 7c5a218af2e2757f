// The Newton-system factorisation IDA runs most often: LU factor + solve of a dense n × n matrix
// through the SUNLinearSolver interface, SUNDIALS' SUNLinSol_Dense against models/core's Eigen
// PartialPivLU solver, side by side on the same matrices (n = 60: rrrur3, 86: rus6 with the work row).
#include <benchmark/benchmark.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Core>

#include "mechsim/core/eigen_dense_lu.hpp"

namespace {

enum Solver { sundials, eigen };

void factorAndSolve(benchmark::State& state, Solver which) {
  const auto n = static_cast<sunindextype>(state.range(0));
  SUNContext context = nullptr;
  SUNContext_Create(nullptr, &context);
  SUNMatrix A = SUNDenseMatrix(n, n, context), work = SUNDenseMatrix(n, n, context);
  N_Vector x = N_VNew_Serial(n, context), b = N_VNew_Serial(n, context);
  SUNLinearSolver solver =
      which == sundials ? SUNLinSol_Dense(x, A, context) : mechsim::core::makeEigenDenseLuSolver(n, context);
  SUNLinSolInitialize(solver);
  // A well-conditioned matrix with pivoting work to do (random, diagonally weighted).
  Eigen::Map<Eigen::MatrixXd> a(SUNDenseMatrix_Data(A), n, n);
  a = Eigen::MatrixXd::Random(n, n) + 4.0 * Eigen::MatrixXd::Identity(n, n);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(b), n).setRandom();
  for (auto _ : state) {
    SUNMatCopy(A, work);  // SUNLinSol_Dense factors in place
    SUNLinSolSetup(solver, work);
    SUNLinSolSolve(solver, work, x, b, 0.0);
    benchmark::DoNotOptimize(N_VGetArrayPointer(x));
  }
  SUNLinSolFree(solver);
  N_VDestroy(x);
  N_VDestroy(b);
  SUNMatDestroy(A);
  SUNMatDestroy(work);
  SUNContext_Free(&context);
}

void BM_DenseLuSundials(benchmark::State& state) { factorAndSolve(state, sundials); }
void BM_DenseLuEigen(benchmark::State& state) { factorAndSolve(state, eigen); }
BENCHMARK(BM_DenseLuSundials)->Arg(60)->Arg(86);
BENCHMARK(BM_DenseLuEigen)->Arg(60)->Arg(86);

}  // namespace
