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
  steps = s.steps;
  residualEvaluations = s.residualEvaluations;
  jacobianResidualEvaluations = s.jacobianResidualEvaluations;
  jacobianEvaluations = s.jacobianEvaluations;
  luFactorizations = s.linearSolverSetups;
  newtonIterations = s.nonlinearIterations;
  errorTestFailures = s.errorTestFailures;
  convergenceFailures = s.nonlinearConvergenceFailures;
  reinitializations = s.reinitializations;
}

void ComponentBase::declareSolverStatistics(SolverStatistics& s) {
  const struct {
    const char* name;
    std::int64_t* value;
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
  for (const auto& c : counters) addLocal(std::string(kSolverStatisticsPrefix) + c.name, c.value, c.description);
}

}  // namespace mechsim::sdk
