#pragma once
// DaeIntegrator: SUNDIALS IDA (variable-order BDF) set up for mechanisms in stabilized index-2
// (Gear–Gupta–Leimkuhler) form, as in SUNDIALS' own idaSlCrank_dns example.
//
//   F(t, y, y') = 0,  y = (q, v, λ, μ): q and v differential, the multipliers λ, μ algebraic.
//
// IDA's local error test is applied to the differential components only (the multipliers of an
// index-2 system are not smooth enough for it to be meaningful). The Newton systems are solved by
// dense LU (Eigen's by default, eigen_dense_lu.hpp). Every IDA failure becomes a DaeError whose
// message says what failed and at which time.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>

#include "mechsim/core/error.hpp"

namespace mechsim::core {

class DaeError : public ModelError {
 public:
  DaeError(const std::string& message, double time) : ModelError(message), time_(time) {}
  double time() const noexcept { return time_; }

 private:
  double time_;
};

// Throw from a residual to ask IDA for a smaller step instead of failing (e.g. a trial point left
// the domain where the model is defined).
class RecoverableResidualError : public ModelError {
 public:
  using ModelError::ModelError;
};

using ConstVectorRef = Eigen::Ref<const Eigen::VectorXd>;
using VectorRef = Eigen::Ref<Eigen::VectorXd>;

// r = F(t, y, y').
using DaeResidualFunction = std::function<void(double t, ConstVectorRef y, ConstVectorRef yp, VectorRef r)>;
// J = ∂F/∂y + cj ∂F/∂y' (dense). Optional: without it IDA uses difference quotients.
using DaeJacobianFunction =
    std::function<void(double t, double cj, ConstVectorRef y, ConstVectorRef yp, Eigen::MatrixXd& J)>;

// Which factorisation solves IDA's Newton systems (both dense LU with partial pivoting).
enum class DaeLinearSolver {
  eigenDense,     // Eigen's PartialPivLU (eigen_dense_lu.hpp): blocked, several times faster
  sundialsDense,  // SUNDIALS' SUNLinSol_Dense: the reference, kept for side-by-side benchmarks
};

struct DaeOptions {
  double relativeTolerance = 1e-8;
  double absoluteTolerance = 1e-10;      // scalar, used unless the vector below is set
  Eigen::VectorXd absoluteTolerances;    // per component (size n) when non-empty; for a GGL system
                                         // see GglDae::absoluteTolerances (loose on multipliers)
  bool suppressAlgebraicErrorControl = true;  // exclude algebraic components from the error test
  double maxStepSize = 0.0;              // 0: no limit
  double initialStepSize = 0.0;          // 0: IDA's own estimate
  int maxOrder = 5;                      // BDF order limit (1..5)
  long maxStepsPerCall = 50000;          // IDA steps allowed between two communication points
  DaeLinearSolver linearSolver = DaeLinearSolver::eigenDense;
  // Residual evaluations one call of the given Jacobian function makes (a structured difference
  // quotient), so that DaeStatistics::jacobianResidualEvaluations counts them as it counts IDA's.
  int residualsPerJacobian = 0;
  // IDASetDeltaCjLSetup: IDA re-forms and re-factors the Newton matrix J = F_y + cj F_y' only when
  // cj = α/h has moved by more than this fraction since the last factorisation. The default is
  // IDA's own 0.25. Under a held input that changes every communication step it re-forms J several
  // times per step (h breathes around each jump); the plants use 0.9 (their `jacobian_reuse`
  // parameter): the modified Newton iteration, with IDA's cj-ratio scaling of the correction,
  // converges with the older matrix, and a convergence failure still forces a fresh one. Measured on
  // the rus6 tracking scenario: 1.02 IDA steps and 0.001 Jacobians per communication step instead of
  // 9.9 and 4.7 (README, "Forward-dynamics speed"). Must lie in [0, 1).
  double jacobianReuseCjChange = 0.25;
  // IDASetNonlinConvCoef: Newton stops when its next correction is estimated below this fraction of
  // the error weights (IDA's 0.33). The algebraic equations (constraints) hold to about this times
  // the tolerance of the components they involve; smaller costs Newton iterations, not steps.
  double newtonConvergenceCoefficient = 0.33;
};

// IDA's counters, summed over re-initialisations (IDAReInit resets IDA's own).
struct DaeStatistics {
  long steps = 0;                           // accepted BDF steps
  long residualEvaluations = 0;             // calls of F for the Newton iteration
  long jacobianResidualEvaluations = 0;     // calls of F for difference-quotient Jacobians (IDA's or
                                            // the Jacobian function's, DaeOptions::residualsPerJacobian)
  long jacobianEvaluations = 0;             // Jacobians formed (analytic or difference quotients)
  long linearSolverSetups = 0;              // LU factorisations of the Newton matrix
  long nonlinearIterations = 0;             // Newton iterations
  long errorTestFailures = 0;               // steps rejected by the local error test
  long nonlinearConvergenceFailures = 0;    // steps rejected because Newton did not converge
  long reinitializations = 0;               // restarts from new initial values (reinitialize)
  long jumpsContinued = 0;                  // derivative jumps IDA integrated across (continueAcrossJump)
  int lastOrder = 0;
  double lastStepSize = 0.0;

  DaeStatistics& operator+=(const DaeStatistics& other);
};

class DaeIntegrator {
 public:
  // differentialIds: 1 for differential components, 0 for algebraic ones (size n).
  DaeIntegrator(int size, DaeResidualFunction residual, Eigen::VectorXd differentialIds,
                DaeOptions options = {}, DaeJacobianFunction jacobian = {});
  ~DaeIntegrator();
  DaeIntegrator(const DaeIntegrator&) = delete;
  DaeIntegrator& operator=(const DaeIntegrator&) = delete;

  // Starts (or restarts, after an input change or an event) from a consistent (t, y, y').
  void reinitialize(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp);
  // Corrects the algebraic components and the derivatives of the differential ones (IDACalcIC with
  // IDA_YA_YDP_INIT), keeping the differential y fixed. firstOutputTime sets IDA's scale for it.
  void correctInitialValues(double firstOutputTime);
  // The residual has just changed at the current time (a held input stepped): the algebraic
  // components jump by `valueJump` (zero on the differential ones, which stay continuous), y'
  // by `rateJump` and y'' by `curvatureJump` (for a mechanism under a torque step: λ, v̇ and
  // q̈ = G v̇). Restarting IDA would discard its history and climb back from order 1 with small
  // steps; continuing as is makes the BDF formulas straddle a kink, whose error estimate forces
  // many small steps, or, with loose tolerances, acts as a delay of the input. Instead IDA goes on
  // integrating the smooth continuation ỹ = y − o(t), with, over the jumps t_k ≤ t,
  //   o(t) = Σ_k valueJump_k + rateJump_k (t − t_k) + curvatureJump_k (t − t_k)² / 2,
  // a known function of time: ỹ, ỹ' and ỹ'' are continuous at t_k, so IDA keeps its order, step
  // size and history. The residual, the Jacobian, the error weights and y(), yp() all see the
  // physical y = ỹ + o(t), y' = ỹ' + o'(t). reinitialize() folds o into y and clears it, and so
  // does this call once the rounding of ỹ + o, |o_i| ε, would exceed 1e-3 of a component's error
  // tolerance rtol |y_i| + atol_i (o grows like the summed jumps times t²). Not after
  // advanceTo(tout, horizon), where IDA may already be past tout.
  void continueAcrossJump(const Eigen::VectorXd& valueJump, const Eigen::VectorXd& rateJump,
                          const Eigen::VectorXd& curvatureJump);
  // Integrates to tout exactly (tout is also IDA's stop time, so it never steps past it).
  void advanceTo(double tout);
  // Integrates to tout but lets IDA step past it, as far as `horizon` (≥ tout), and interpolate y, y'
  // at tout. Only for residuals without a discontinuity at tout (inputs given as functions of
  // time). Landing exactly on every tout can force a tiny last step, where the index-2 multipliers
  // are as noisy as the Newton tolerance allows.
  void advanceTo(double tout, double horizon);

  double time() const noexcept { return t_; }
  const Eigen::VectorXd& y() const noexcept { return y_; }
  const Eigen::VectorXd& yp() const noexcept { return yp_; }
  int size() const noexcept { return n_; }
  DaeStatistics statistics() const;
  const DaeOptions& options() const noexcept { return options_; }

 private:
  void storeSolution(double t);  // y_, yp_ = IDA's ỹ, ỹ' at t plus the jump offset

  struct Impl;
  std::unique_ptr<Impl> impl_;
  int n_;
  DaeOptions options_;
  DaeStatistics earlierRuns_;  // counters of the IDA runs before the last reinitialize
  double t_ = 0.0;
  Eigen::VectorXd y_, yp_;
};

}  // namespace mechsim::core
