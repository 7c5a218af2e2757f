#include "mechsim/host/solver_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "mechsim/value.hpp"

namespace mechsim::host {

std::vector<SolverCounters> solverCounters(const Diagram& diagram) {
  const Experiment& e = diagram.experiment();
  const double steps = std::max(1.0, std::round((e.stop - e.start) / e.step));
  const std::size_t prefix = std::strlen(kSolverStatisticsPrefix);
  std::vector<SolverCounters> all;
  for (const Instance& instance : diagram.instances()) {
    SolverCounters c{instance.name, steps, {}};
    for (const VariableInfo& v : instance.component->info().variables) {
      if (v.causality != Causality::local || v.name.compare(0, prefix, kSolverStatisticsPrefix) != 0) continue;
      Value value;  // Int64 counters (plugins/sdk solver_statistics.hpp); any number type is read
      if (getValue(*instance.component, v, value) == Status::ok && v.type != VariableType::string)
        c.perStep.emplace_back(v.name.substr(prefix), toNumber(value) / steps);
    }
    if (!c.perStep.empty()) all.push_back(std::move(c));
  }
  return all;
}

std::vector<std::string> solverSummary(const Diagram& diagram) {
  std::vector<std::string> lines;
  for (const SolverCounters& c : solverCounters(diagram)) {
    std::ostringstream os;
    os.precision(3);
    os << c.component << ": IDA per communication step (" << static_cast<long long>(c.communicationSteps) << "):";
    for (std::size_t k = 0; k < c.perStep.size(); ++k)
      os << (k ? ", " : " ") << c.perStep[k].first << " " << c.perStep[k].second;
    lines.push_back(os.str());
  }
  return lines;
}

}  // namespace mechsim::host
