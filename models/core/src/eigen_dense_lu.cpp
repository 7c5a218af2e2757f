#include "mechsim/core/eigen_dense_lu.hpp"

#include <sunmatrix/sunmatrix_dense.h>
#include <nvector/nvector_serial.h>

#include <Eigen/LU>
#include <cmath>
#include <new>

namespace mechsim::core {

namespace {

struct Content {
  explicit Content(long n) : lu(static_cast<Eigen::Index>(n)) {}
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  sunindextype lastFlag = 0;
};

Content& content(SUNLinearSolver s) { return *static_cast<Content*>(s->content); }

Eigen::Map<Eigen::MatrixXd> view(SUNMatrix A) {
  return {SUNDenseMatrix_Data(A), static_cast<Eigen::Index>(SUNDenseMatrix_Rows(A)),
          static_cast<Eigen::Index>(SUNDenseMatrix_Columns(A))};
}

SUNLinearSolver_Type type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int initialize(SUNLinearSolver s) {
  content(s).lastFlag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

int setup(SUNLinearSolver s, SUNMatrix A) {
  Content& c = content(s);
  if (SUNMatGetID(A) != SUNMATRIX_DENSE || SUNDenseMatrix_Rows(A) != c.lu.rows() ||
      SUNDenseMatrix_Columns(A) != c.lu.rows())
    return c.lastFlag = SUNLS_ILL_INPUT;
  c.lu.compute(view(A));
  // PartialPivLU does not stop at a zero pivot; report it (and a non-finite one) as SUNLinSol_Dense
  // does, with the failing column + 1, so IDA treats it as a recoverable failure and cuts the step.
  const auto diagonal = c.lu.matrixLU().diagonal();
  for (Eigen::Index k = 0; k < diagonal.size(); ++k)
    if (!(diagonal[k] != 0.0) || !std::isfinite(diagonal[k])) return c.lastFlag = k + 1;
  return c.lastFlag = SUNLS_SUCCESS;
}

int solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, realtype) {
  Content& c = content(s);
  const auto n = static_cast<Eigen::Index>(N_VGetLength(b));
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(x), n) = c.lu.solve(Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(b), n));
  return c.lastFlag = SUNLS_SUCCESS;
}

sunindextype lastFlag(SUNLinearSolver s) { return content(s).lastFlag; }

int space(SUNLinearSolver s, long* realWords, long* integerWords) {
  const long n = static_cast<long>(content(s).lu.rows());
  *realWords = n * n;
  *integerWords = n;
  return SUNLS_SUCCESS;
}

int destroy(SUNLinearSolver s) {
  if (!s) return SUNLS_SUCCESS;
  delete static_cast<Content*>(s->content);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

}  // namespace

SUNLinearSolver makeEigenDenseLuSolver(long n, SUNContext context) {
  SUNLinearSolver s = SUNLinSolNewEmpty(context);
  if (!s) return nullptr;
  s->ops->gettype = type;
  s->ops->getid = id;
  s->ops->initialize = initialize;
  s->ops->setup = setup;
  s->ops->solve = solve;
  s->ops->lastflag = lastFlag;
  s->ops->space = space;
  s->ops->free = destroy;
  s->content = new (std::nothrow) Content(n);
  if (!s->content) {
    SUNLinSolFreeEmpty(s);
    return nullptr;
  }
  return s;
}

}  // namespace mechsim::core
