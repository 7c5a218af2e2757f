#include "mechsim/core/dae_integrator.hpp"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstdlib>
#include <sstream>

#include "mechsim/core/eigen_dense_lu.hpp"

namespace mechsim::core {

namespace {

using Map = Eigen::Map<Eigen::VectorXd>;
using ConstMap = Eigen::Map<const Eigen::VectorXd>;

Map view(N_Vector v) { return Map(N_VGetArrayPointer(v), N_VGetLength(v)); }

}  // namespace

struct DaeIntegrator::Impl {
  SUNContext context = nullptr;
  void* ida = nullptr;
  N_Vector y = nullptr, yp = nullptr, ids = nullptr, atol = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver linearSolver = nullptr;
  DaeResidualFunction residual;
  DaeJacobianFunction jacobian;
  Eigen::MatrixXd jacobianScratch;
  std::string callbackError;  // an exception message raised inside a callback
  double callbackTime = 0.0;  // the time at which that callback was evaluated
  std::string idaMessage;     // the last message IDA reported

  ~Impl() {
    if (ida) IDAFree(&ida);
    if (linearSolver) SUNLinSolFree(linearSolver);
    if (matrix) SUNMatDestroy(matrix);
    for (N_Vector v : {y, yp, ids, atol})
      if (v) N_VDestroy(v);
    if (context) SUNContext_Free(&context);
  }

  static int residualCallback(realtype t, N_Vector y, N_Vector yp, N_Vector r, void* data) {
    auto* self = static_cast<Impl*>(data);
    Map rr = view(r);
    try {
      self->residual(t, view(y), view(yp), rr);
      return rr.allFinite() ? 0 : 1;  // a non-finite residual is retried with a smaller step
    } catch (const RecoverableResidualError&) {
      return 1;
    } catch (const std::exception& e) {
      self->recordCallbackError("the residual", t, e);
      return -1;
    }
  }

  static int jacobianCallback(realtype t, realtype cj, N_Vector y, N_Vector yp, N_Vector, SUNMatrix J,
                              void* data, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(data);
    try {
      self->jacobian(t, cj, view(y), view(yp), self->jacobianScratch);
      const auto n = self->jacobianScratch.rows();
      // SUNDIALS dense matrices are column-major with leading dimension = rows, as Eigen's.
      Eigen::Map<Eigen::MatrixXd>(SUNDenseMatrix_Data(J), n, n) = self->jacobianScratch;
      return self->jacobianScratch.allFinite() ? 0 : 1;
    } catch (const RecoverableResidualError&) {
      return 1;
    } catch (const std::exception& e) {
      self->recordCallbackError("the Jacobian", t, e);
      return -1;
    }
  }

  // Keeps the first unrecoverable callback failure: IDA reports it later, at its last good time.
  void recordCallbackError(const char* what, double t, const std::exception& e) {
    if (!callbackError.empty()) return;
    std::ostringstream os;
    os.precision(10);
    os << what << " failed at t = " << t << " s: " << e.what();
    callbackError = os.str();
    callbackTime = t;
  }

  static void errorHandler(int, const char* module, const char* function, char* message, void* data) {
    auto* self = static_cast<Impl*>(data);
    self->idaMessage = std::string(module) + "/" + function + ": " + message;
  }

  // Throws a DaeError for a failed IDA call.
  void check(int flag, const char* call, double t) {
    if (flag >= 0) return;
    std::ostringstream os;
    os.precision(10);
    char* flagName = IDAGetReturnFlagName(flag);  // allocated by SUNDIALS
    os << call << " failed at t = " << t << " s with " << flagName;
    free(flagName);
    // A failing model callback is the cause; its own time is the one worth reporting.
    const double failureTime = callbackError.empty() ? t : callbackTime;
    if (!callbackError.empty()) os << "; " << callbackError;
    else if (!idaMessage.empty()) os << " (" << idaMessage << ")";
    callbackError.clear();
    idaMessage.clear();
    throw DaeError(os.str(), failureTime);
  }
};

DaeIntegrator::DaeIntegrator(int size, DaeResidualFunction residual, Eigen::VectorXd differentialIds,
                             DaeOptions options, DaeJacobianFunction jacobian)
    : impl_(std::make_unique<Impl>()), n_(size), options_(options), y_(Eigen::VectorXd::Zero(size)), yp_(y_) {
  if (size <= 0) throw InvalidInputError("DaeIntegrator: size must be > 0");
  if (differentialIds.size() != size)
    throw InvalidInputError("DaeIntegrator: differentialIds has the wrong size");
  if (options.absoluteTolerances.size() != 0 && options.absoluteTolerances.size() != size)
    throw InvalidInputError("DaeIntegrator: absoluteTolerances has the wrong size");
  if (options.residualsPerJacobian < 0) throw InvalidInputError("DaeIntegrator: residualsPerJacobian must be >= 0");
  if (!(options.jacobianReuseCjChange >= 0.0 && options.jacobianReuseCjChange < 1.0))
    throw InvalidInputError("DaeIntegrator: jacobianReuseCjChange must lie in [0, 1)");
  Impl& m = *impl_;
  m.residual = std::move(residual);
  m.jacobian = std::move(jacobian);
  m.jacobianScratch.resize(size, size);

  if (SUNContext_Create(nullptr, &m.context) != 0) throw DaeError("SUNContext_Create failed", 0.0);
  m.y = N_VNew_Serial(size, m.context);
  m.yp = N_VNew_Serial(size, m.context);
  m.ids = N_VNew_Serial(size, m.context);
  view(m.y).setZero();
  view(m.yp).setZero();
  view(m.ids) = differentialIds;

  m.ida = IDACreate(m.context);
  if (!m.ida) throw DaeError("IDACreate failed", 0.0);
  IDASetErrHandlerFn(m.ida, &Impl::errorHandler, &m);  // keep IDA's messages for our errors
  m.check(IDAInit(m.ida, &Impl::residualCallback, 0.0, m.y, m.yp), "IDAInit", 0.0);
  m.check(IDASetUserData(m.ida, &m), "IDASetUserData", 0.0);
  if (options.absoluteTolerances.size() == size) {
    m.atol = N_VNew_Serial(size, m.context);
    view(m.atol) = options.absoluteTolerances;
    m.check(IDASVtolerances(m.ida, options.relativeTolerance, m.atol), "IDASVtolerances", 0.0);
  } else {
    m.check(IDASStolerances(m.ida, options.relativeTolerance, options.absoluteTolerance),
            "IDASStolerances", 0.0);
  }
  m.check(IDASetId(m.ida, m.ids), "IDASetId", 0.0);  // which components are differential
  m.check(IDASetSuppressAlg(m.ida, options.suppressAlgebraicErrorControl ? SUNTRUE : SUNFALSE),
          "IDASetSuppressAlg", 0.0);
  m.matrix = SUNDenseMatrix(size, size, m.context);  // dense Newton matrix
  m.linearSolver = options.linearSolver == DaeLinearSolver::eigenDense
                       ? makeEigenDenseLuSolver(size, m.context)   // LU with partial pivoting (Eigen)
                       : SUNLinSol_Dense(m.y, m.matrix, m.context);  // the same, SUNDIALS' own
  if (!m.matrix || !m.linearSolver) throw DaeError("DaeIntegrator: cannot allocate the linear solver", 0.0);
  m.check(IDASetLinearSolver(m.ida, m.linearSolver, m.matrix), "IDASetLinearSolver", 0.0);
  if (m.jacobian) m.check(IDASetJacFn(m.ida, &Impl::jacobianCallback), "IDASetJacFn", 0.0);
  m.check(IDASetMaxNumSteps(m.ida, options.maxStepsPerCall), "IDASetMaxNumSteps", 0.0);
  m.check(IDASetMaxOrd(m.ida, options.maxOrder), "IDASetMaxOrd", 0.0);
  m.check(IDASetDeltaCjLSetup(m.ida, options.jacobianReuseCjChange), "IDASetDeltaCjLSetup", 0.0);
  if (options.maxStepSize > 0.0) m.check(IDASetMaxStep(m.ida, options.maxStepSize), "IDASetMaxStep", 0.0);
  if (options.initialStepSize > 0.0)
    m.check(IDASetInitStep(m.ida, options.initialStepSize), "IDASetInitStep", 0.0);
}

DaeIntegrator::~DaeIntegrator() = default;

void DaeIntegrator::reinitialize(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp) {
  if (y.size() != n_ || yp.size() != n_) throw InvalidInputError("DaeIntegrator::reinitialize: wrong size");
  if (!y.allFinite() || !yp.allFinite())
    throw InvalidInputError("DaeIntegrator::reinitialize: non-finite initial values");
  Impl& m = *impl_;
  earlierRuns_ = statistics();  // IDAReInit zeroes IDA's counters
  ++earlierRuns_.reinitializations;
  view(m.y) = y;
  view(m.yp) = yp;
  m.check(IDAReInit(m.ida, t, m.y, m.yp), "IDAReInit", t);
  t_ = t;
  y_ = y;
  yp_ = yp;
}

void DaeIntegrator::correctInitialValues(double firstOutputTime) {
  Impl& m = *impl_;
  m.check(IDACalcIC(m.ida, IDA_YA_YDP_INIT, firstOutputTime), "IDACalcIC", t_);
  m.check(IDAGetConsistentIC(m.ida, m.y, m.yp), "IDAGetConsistentIC", t_);
  y_ = view(m.y);
  yp_ = view(m.yp);
}

void DaeIntegrator::advanceTo(double tout) { advanceTo(tout, tout); }

void DaeIntegrator::advanceTo(double tout, double horizon) {
  if (!(horizon >= tout)) {
    std::ostringstream os;
    os << "DaeIntegrator::advanceTo(" << tout << ", " << horizon << "): the horizon is before the output time";
    throw InvalidInputError(os.str());
  }
  if (!(tout > t_)) {
    if (tout == t_) return;
    std::ostringstream os;
    os << "DaeIntegrator::advanceTo(" << tout << ") is behind the current time " << t_;
    throw InvalidInputError(os.str());
  }
  Impl& m = *impl_;
  // Never step past the horizon. After an earlier call with a longer horizon IDA may already be
  // beyond tout; it then only interpolates back, with no new stop time.
  realtype internal = t_;
  IDAGetCurrentTime(m.ida, &internal);
  if (horizon > internal) m.check(IDASetStopTime(m.ida, horizon), "IDASetStopTime", t_);
  realtype reached = t_;
  const int flag = IDASolve(m.ida, tout, &reached, m.y, m.yp, IDA_NORMAL);
  if (flag < 0) {
    realtype tcur = reached;
    IDAGetCurrentTime(m.ida, &tcur);
    m.check(flag, "IDASolve", tcur);
  }
  t_ = tout;
  y_ = view(m.y);
  yp_ = view(m.yp);
}

DaeStatistics& DaeStatistics::operator+=(const DaeStatistics& o) {
  steps += o.steps;
  residualEvaluations += o.residualEvaluations;
  jacobianResidualEvaluations += o.jacobianResidualEvaluations;
  jacobianEvaluations += o.jacobianEvaluations;
  linearSolverSetups += o.linearSolverSetups;
  nonlinearIterations += o.nonlinearIterations;
  errorTestFailures += o.errorTestFailures;
  nonlinearConvergenceFailures += o.nonlinearConvergenceFailures;
  reinitializations += o.reinitializations;
  lastOrder = o.lastOrder;
  lastStepSize = o.lastStepSize;
  return *this;
}

DaeStatistics DaeIntegrator::statistics() const {
  const Impl& m = *impl_;
  DaeStatistics s;
  long v = 0;
  IDAGetNumSteps(m.ida, &v), s.steps = v;
  IDAGetNumResEvals(m.ida, &v), s.residualEvaluations = v;
  IDAGetNumLinResEvals(m.ida, &v), s.jacobianResidualEvaluations = v;
  IDAGetNumJacEvals(m.ida, &v), s.jacobianEvaluations = v;
  if (m.jacobian) s.jacobianResidualEvaluations += s.jacobianEvaluations * options_.residualsPerJacobian;
  IDAGetNumLinSolvSetups(m.ida, &v), s.linearSolverSetups = v;
  IDAGetNumErrTestFails(m.ida, &v), s.errorTestFailures = v;
  IDAGetNumNonlinSolvIters(m.ida, &v), s.nonlinearIterations = v;
  IDAGetNumNonlinSolvConvFails(m.ida, &v), s.nonlinearConvergenceFailures = v;
  int order = 0;
  IDAGetLastOrder(m.ida, &order);
  s.lastOrder = order;
  realtype h = 0;
  IDAGetLastStep(m.ida, &h);
  s.lastStepSize = h;
  DaeStatistics total = earlierRuns_;
  total += s;
  return total;
}

}  // namespace mechsim::core
