#pragma once
// The components' integrator counters after a run: every local named solver.<counter>
// (kSolverStatisticsPrefix), divided by the number of communication steps. `mechsim run` prints
// them ("plant: IDA per communication step (10000): steps 1.02, jacobian_evaluations 0.003, ...");
// the real-time benchmarks report them as counters.
#include <string>
#include <utility>
#include <vector>

#include "mechsim/host/diagram.hpp"

namespace mechsim::host {

struct SolverCounters {
  std::string component;
  double communicationSteps = 0;
  std::vector<std::pair<std::string, double>> perStep;  // counter name without the prefix, value / steps
};

// One entry per component that has solver counters, in scenario order.
std::vector<SolverCounters> solverCounters(const Diagram& diagram);
// The same as one summary line per component.
std::vector<std::string> solverSummary(const Diagram& diagram);

}  // namespace mechsim::host
