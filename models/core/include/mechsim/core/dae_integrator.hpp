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
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int n_;
  DaeOptions options_;
  DaeStatistics earlierRuns_;  // counters of the IDA runs before the last reinitialize
  double t_ = 0.0;
  Eigen::VectorXd y_, yp_;
};

}  // namespace mechsim::core
