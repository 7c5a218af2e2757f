#pragma once
// One case of a sweep, run in this process: the base scenario with the case's `--set` assignments
// (and the sweep's stop), the metrics' targets recorded, the run, the metrics. A failure of the case
// (an invalid value, a component that fails) is its result, not an exception.
#include <cstdint>
#include <string>
#include <vector>

#include "mechsim/host/plugin_loader.hpp"
#include "mechsim/host/scenario.hpp"
#include "mechsim/host/sweep.hpp"
#include "mechsim/host/sweep_metrics.hpp"

namespace mechsim::host {

// The base scenario of a sweep: parsed from `text`, the text kept for the results and the hash.
struct SweepBase {
  Scenario scenario;
  std::string text;
};

SweepBase loadSweepBase(const Sweep& sweep);

// missing: no result yet (not run, or its process or Slurm task did not finish).
enum class CaseStatus { ok, failed, missing };
const char* toString(CaseStatus status) noexcept;

struct CaseRecord {
  std::size_t id = 0;
  std::string hash;            // caseHash()
  std::vector<double> values;  // the parameters, as in SweepCase
  CaseStatus status = CaseStatus::missing;
  std::string message;         // why it failed or is missing; empty if ok
  double wallTime = 0.0;       // seconds: building the diagram, the run, the metrics
  std::vector<double> metrics; // one per MetricSpec (NaN unless ok)
  SeriesSink series;           // every recorded variable (keep: all and ok), else empty
};

// Identifies a case's result across runs: 16 hex digits of FNV-1a (64 bit) over the base scenario
// text and everything of the sweep that changes the case's result (stop, metrics, keep, the case's
// assignments). Two cases of one sweep differ in their assignments, so in their hashes.
std::string caseHash(const Sweep& sweep, const SweepBase& base, const SweepCase& c);

// The base scenario with the sweep's stop and the metrics' targets recorded. Throws HostError
// (a stop that is not a whole number of steps).
Scenario sweepScenario(const Sweep& sweep, const SweepBase& base);
// sweepScenario with the case's assignments. Throws HostError.
Scenario caseScenario(const Sweep& sweep, const SweepBase& base, const SweepCase& c);

// Checks once, before any case runs, what does not depend on the case's values: the base scenario
// builds with the sweep's stop and the metrics' targets, and every varied parameter is a parameter
// (or the parameter_set) of a component. Throws HostError naming file:line.
void validateSweep(const Sweep& sweep, const SweepBase& base, const PluginRegistry& plugins);

// Builds and runs the case on one thread; never throws for the case's own failure.
CaseRecord runCase(const Sweep& sweep, const SweepBase& base, const SweepCase& c, const PluginRegistry& plugins);

}  // namespace mechsim::host
