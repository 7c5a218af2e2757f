#pragma once
// DaeIntegrator: SUNDIALS IDA (variable-order BDF) set up for mechanisms in stabilized index-2
// (Gear–Gupta–Leimkuhler) form, as in SUNDIALS' own idaSlCrank_dns example.
//
//   F(t, y, y') = 0,  y = (q, v, λ, μ): q and v differential, the multipliers λ, μ algebraic.
//
// IDA's local error test is applied to the differential components only (the multipliers of an
// index-2 system are not smooth enough for it to be meaningful). Every IDA failure becomes a
// DaeError whose message says what failed and at which time.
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
};

struct DaeStatistics {
  long steps = 0;
  long residualEvaluations = 0;
  long jacobianEvaluations = 0;
  long errorTestFailures = 0;
  long nonlinearIterations = 0;
  long nonlinearConvergenceFailures = 0;
  int lastOrder = 0;
  double lastStepSize = 0.0;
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

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int n_;
  double t_ = 0.0;
  Eigen::VectorXd y_, yp_;
};

}  // namespace mechsim::core
