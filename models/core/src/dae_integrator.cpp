#include "mechsim/core/dae_integrator.hpp"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_newton.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "mechsim/core/eigen_dense_lu.hpp"

namespace mechsim::core {

namespace {

using Map = Eigen::Map<Eigen::VectorXd>;
using ConstMap = Eigen::Map<const Eigen::VectorXd>;

Map view(N_Vector v) { return Map(N_VGetArrayPointer(v), N_VGetLength(v)); }

}  // namespace

// o(t) = value + rate τ + curvature τ²/2, τ = t − since (continueAcrossJump).
struct JumpOffset {
  bool active = false;
  double since = 0.0;
  Eigen::VectorXd value, rate, curvature;

  void clear() { active = false; }
  // y + o(t) and y' + o'(t) into the scratch vectors.
  void shift(double t, ConstVectorRef y, ConstVectorRef yp, Eigen::VectorXd& yOut, Eigen::VectorXd& ypOut) const {
    const double tau = t - since;
    yOut = y + value + tau * rate + (0.5 * tau * tau) * curvature;
    ypOut = yp + rate + tau * curvature;
  }
};

struct DaeIntegrator::Impl {
  SUNContext context = nullptr;
  void* ida = nullptr;
  N_Vector y = nullptr, yp = nullptr, ids = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver linearSolver = nullptr;
  SUNNonlinearSolver newton = nullptr;
  double firstCorrectionNorm = 0.0;  // of the current Newton iteration
  DaeResidualFunction residual;
  DaeJacobianFunction jacobian;
  Eigen::MatrixXd jacobianScratch;
  JumpOffset offset;
  Eigen::VectorXd yShifted, ypShifted;  // y + o(t), y' + o'(t)
  double relativeTolerance = 0.0;
  Eigen::VectorXd absoluteTolerances;   // per component, for the error weights of the shifted y
  std::string callbackError;  // an exception message raised inside a callback
  double callbackTime = 0.0;  // the time at which that callback was evaluated
  std::string idaMessage;     // the last message IDA reported

  ~Impl() {
    if (ida) IDAFree(&ida);
    if (linearSolver) SUNLinSolFree(linearSolver);
    if (newton) SUNNonlinSolFree(newton);
    if (matrix) SUNMatDestroy(matrix);
    for (N_Vector v : {y, yp, ids})
      if (v) N_VDestroy(v);
    if (context) SUNContext_Free(&context);
  }

  static int residualCallback(realtype t, N_Vector y, N_Vector yp, N_Vector r, void* data) {
    auto* self = static_cast<Impl*>(data);
    Map rr = view(r);
    try {
      if (self->offset.active) {
        self->offset.shift(t, view(y), view(yp), self->yShifted, self->ypShifted);
        self->residual(t, self->yShifted, self->ypShifted, rr);
      } else {
        self->residual(t, view(y), view(yp), rr);
      }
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
      if (self->offset.active) {  // ∂/∂ỹ = ∂/∂y: o(t) does not depend on y
        self->offset.shift(t, view(y), view(yp), self->yShifted, self->ypShifted);
        self->jacobian(t, cj, self->yShifted, self->ypShifted, self->jacobianScratch);
      } else {
        self->jacobian(t, cj, view(y), view(yp), self->jacobianScratch);
      }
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

  // IDA's own error weights 1 / (rtol |y_i| + atol_i) (IDASVtolerances), but of the physical
  // y = ỹ + o(t_n) while a jump offset is active, so that a shifted component keeps its weight.
  static int errorWeightCallback(N_Vector y, N_Vector ewt, void* data) {
    auto* self = static_cast<Impl*>(data);
    Map w = view(ewt);
    if (self->offset.active) {
      realtype tn = self->offset.since;
      IDAGetCurrentTime(self->ida, &tn);
      const JumpOffset& o = self->offset;
      const double tau = tn - o.since;
      w = (self->relativeTolerance * (view(y) + o.value + tau * o.rate + (0.5 * tau * tau) * o.curvature).cwiseAbs() +
           self->absoluteTolerances)
              .cwiseInverse();
    } else {
      w = (self->relativeTolerance * view(y).cwiseAbs() + self->absoluteTolerances).cwiseInverse();
    }
    return w.allFinite() && (w.array() > 0).all() ? 0 : -1;
  }

  // IDA's Newton convergence test, ‖δ_m‖ rate/(1 − rate) ≤ tol in the error-weight norm, except
  // for the first correction: IDA judges it by the rate of an earlier step, which with a Newton
  // matrix kept over many steps (DaeOptions::jacobianReuseCjChange) can be tiny, so that the
  // algebraic equations (the constraints Φ = 0, J v = 0) hold only to the size of that correction.
  // Here the first correction passes only if it would for any rate up to 0.95 (rate/(1 − rate) =
  // 20, IDA's own value for a fresh matrix); otherwise a second iteration measures the rate.
  static int newtonConvergenceTest(SUNNonlinearSolver nls, N_Vector, N_Vector correction, realtype tol, N_Vector ewt,
                                   void* data) {
    auto* self = static_cast<Impl*>(data);
    int m = 0;
    SUNNonlinSolGetCurIter(nls, &m);
    const double norm = N_VWrmsNorm(correction, ewt);
    constexpr double kUnknownRateFactor = 20.0, kDivergent = 0.9;  // IDA's TWENTY and RATEMAX
    if (m == 0) {
      self->firstCorrectionNorm = norm;
      return kUnknownRateFactor * norm <= tol ? SUN_NLS_SUCCESS : SUN_NLS_CONTINUE;
    }
    const double rate = std::pow(norm / self->firstCorrectionNorm, 1.0 / m);
    if (rate > kDivergent) return SUN_NLS_CONV_RECVR;
    return rate / (1.0 - rate) * norm <= tol ? SUN_NLS_SUCCESS : SUN_NLS_CONTINUE;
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
  m.relativeTolerance = options.relativeTolerance;
  m.absoluteTolerances = options.absoluteTolerances.size() == size
                             ? options.absoluteTolerances
                             : Eigen::VectorXd::Constant(size, options.absoluteTolerance);
  m.check(IDAWFtolerances(m.ida, &Impl::errorWeightCallback), "IDAWFtolerances", 0.0);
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
  // IDA's own Newton solver, with the convergence test above in place of IDA's.
  m.newton = SUNNonlinSol_Newton(m.y, m.context);
  if (!m.newton) throw DaeError("DaeIntegrator: cannot allocate the Newton solver", 0.0);
  m.check(IDASetNonlinearSolver(m.ida, m.newton), "IDASetNonlinearSolver", 0.0);
  if (SUNNonlinSolSetConvTestFn(m.newton, &Impl::newtonConvergenceTest, &m) != SUN_NLS_SUCCESS)
    throw DaeError("DaeIntegrator: cannot set the Newton convergence test", 0.0);
  m.check(IDASetMaxNumSteps(m.ida, options.maxStepsPerCall), "IDASetMaxNumSteps", 0.0);
  m.check(IDASetMaxOrd(m.ida, options.maxOrder), "IDASetMaxOrd", 0.0);
  m.check(IDASetDeltaCjLSetup(m.ida, options.jacobianReuseCjChange), "IDASetDeltaCjLSetup", 0.0);
  m.check(IDASetNonlinConvCoef(m.ida, options.newtonConvergenceCoefficient), "IDASetNonlinConvCoef", 0.0);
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
  m.offset.clear();
  t_ = t;
  y_ = y;
  yp_ = yp;
}

void DaeIntegrator::correctInitialValues(double firstOutputTime) {
  Impl& m = *impl_;
  m.check(IDACalcIC(m.ida, IDA_YA_YDP_INIT, firstOutputTime), "IDACalcIC", t_);
  m.check(IDAGetConsistentIC(m.ida, m.y, m.yp), "IDAGetConsistentIC", t_);
  storeSolution(t_);
}

void DaeIntegrator::continueAcrossJump(const Eigen::VectorXd& valueJump, const Eigen::VectorXd& rateJump,
                                       const Eigen::VectorXd& curvatureJump) {
  for (const auto& [name, jump] : {std::pair<const char*, const Eigen::VectorXd*>{"valueJump", &valueJump},
                                   {"rateJump", &rateJump},
                                   {"curvatureJump", &curvatureJump}}) {
    std::ostringstream os;
    if (jump->size() != n_) os << name << " has " << jump->size() << " entries, the system " << n_;
    else if (!jump->allFinite()) os << name << " is not finite";
    if (!os.str().empty()) throw InvalidInputError("DaeIntegrator::continueAcrossJump: " + os.str());
  }
  Impl& m = *impl_;
  const auto differential = view(m.ids).array() != 0.0;
  if ((differential && valueJump.array() != 0.0).any())
    throw InvalidInputError("DaeIntegrator::continueAcrossJump: valueJump moves a differential component");
  realtype internal = t_;
  IDAGetCurrentTime(m.ida, &internal);
  if (internal != t_) {
    std::ostringstream os;
    os.precision(17);
    os << "DaeIntegrator::continueAcrossJump at t = " << t_ << " s: IDA has already stepped to " << internal
       << " s (advanceTo with a horizon); a jump can only be continued from where IDA stands";
    throw InvalidInputError(os.str());
  }
  JumpOffset& o = m.offset;
  if (!o.active) {
    o.value = valueJump;
    o.rate = rateJump;
    o.curvature = curvatureJump;
    o.active = true;
  } else {  // re-expand about t_: o(t_) and o'(t_) become the value and rate, the new jump adds on
    const double tau = t_ - o.since;
    o.value += tau * o.rate + (0.5 * tau * tau) * o.curvature + valueJump;
    o.rate += tau * o.curvature + rateJump;
    o.curvature += curvatureJump;
  }
  o.since = t_;
  ++earlierRuns_.jumpsContinued;
  // The history of ỹ is unchanged; only the residual and y = ỹ + o, y' = ỹ' + o' moved on.
  y_ += valueJump;
  yp_ += rateJump;
  constexpr double kRoundingShare = 1e-3 / std::numeric_limits<double>::epsilon();
  if ((o.value.array().abs() > kRoundingShare * (m.relativeTolerance * y_.array().abs() + m.absoluteTolerances.array()))
          .any())
    reinitialize(t_, y_, yp_);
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
  storeSolution(tout);
}

void DaeIntegrator::storeSolution(double t) {
  const Impl& m = *impl_;
  if (m.offset.active) {
    m.offset.shift(t, view(m.y), view(m.yp), y_, yp_);
  } else {
    y_ = view(m.y);
    yp_ = view(m.yp);
  }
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
  jumpsContinued += o.jumpsContinued;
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
