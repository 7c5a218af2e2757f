#pragma once
// IDA's run counters (core::DaeStatistics) as local variables `solver.*` of a plant, so that a
// scenario can record them per communication step and `mechsim run` prints them in its summary.
// Declared by ComponentBase::declareSolverStatistics, refreshed by set() after every step.
#include <cstdint>

#include "mechsim/core/dae_integrator.hpp"

namespace mechsim::sdk {

// The plants' `jacobian_reuse` parameter (core::DaeOptions::jacobianReuseCjChange): default and text.
inline constexpr double kPlantJacobianReuse = 0.9;
inline constexpr const char* kJacobianReuseDescription =
    "IDA re-forms its Newton matrix when cj = alpha/h moved by more than this fraction (IDASetDeltaCjLSetup; "
    "IDA's default 0.25 re-forms it several times per held-input step); in [0, 1)";
// Throws InvalidInputError naming the parameter unless 0 <= value < 1.
void requireJacobianReuse(const char* parameter, double value);

// Counts, so Int64 variables.
struct SolverStatistics {
  std::int64_t steps = 0;
  std::int64_t residualEvaluations = 0;
  std::int64_t jacobianResidualEvaluations = 0;
  std::int64_t jacobianEvaluations = 0;
  std::int64_t luFactorizations = 0;
  std::int64_t newtonIterations = 0;
  std::int64_t errorTestFailures = 0;
  std::int64_t convergenceFailures = 0;
  std::int64_t reinitializations = 0;

  void set(const core::DaeStatistics& s);
};

}  // namespace mechsim::sdk
