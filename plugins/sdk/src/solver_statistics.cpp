#include "mechsim/sdk/solver_statistics.hpp"

#include <sstream>

#include "mechsim/core/error.hpp"
#include "mechsim/sdk/component_base.hpp"

namespace mechsim::sdk {

void requireJacobianReuse(const char* parameter, double value) {
  if (value >= 0.0 && value < 1.0) return;
  std::ostringstream os;
  os << "parameter '" << parameter << "' = " << value << " must lie in [0, 1)";
  throw core::InvalidInputError(os.str());
}

void SolverStatistics::set(const core::DaeStatistics& s) {
  steps = static_cast<double>(s.steps);
  residualEvaluations = static_cast<double>(s.residualEvaluations);
  jacobianResidualEvaluations = static_cast<double>(s.jacobianResidualEvaluations);
  jacobianEvaluations = static_cast<double>(s.jacobianEvaluations);
  luFactorizations = static_cast<double>(s.linearSolverSetups);
  newtonIterations = static_cast<double>(s.nonlinearIterations);
  errorTestFailures = static_cast<double>(s.errorTestFailures);
  convergenceFailures = static_cast<double>(s.nonlinearConvergenceFailures);
  reinitializations = static_cast<double>(s.reinitializations);
}

void ComponentBase::declareSolverStatistics(SolverStatistics& s) {
  const struct {
    const char* name;
    double* value;
    const char* description;
  } counters[] = {
      {"steps", &s.steps, "IDA steps since the start"},
      {"residual_evaluations", &s.residualEvaluations, "residual evaluations of the Newton iteration"},
      {"jacobian_residual_evaluations", &s.jacobianResidualEvaluations,
       "residual evaluations for difference-quotient Jacobians"},
      {"jacobian_evaluations", &s.jacobianEvaluations, "Newton-matrix (Jacobian) evaluations"},
      {"lu_factorizations", &s.luFactorizations, "LU factorisations of the Newton matrix"},
      {"newton_iterations", &s.newtonIterations, "Newton iterations"},
      {"error_test_failures", &s.errorTestFailures, "steps rejected by the local error test"},
      {"convergence_failures", &s.convergenceFailures, "steps rejected for Newton non-convergence"},
      {"reinitializations", &s.reinitializations, "(re)starts of IDA from consistent values, the first included"},
  };
  for (const auto& c : counters) addLocal(std::string(kSolverStatisticsPrefix) + c.name, c.value, "1", c.description);
}

}  // namespace mechsim::sdk
