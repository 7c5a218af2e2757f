#pragma once
// A sweep file (parameter study, host/README.md "Parameter studies"): a base scenario, the
// parameters to vary (grid axes and random axes), the metrics taken from each case's run, and where
// the results go. Every element keeps `where` ("file:line") so later errors can point at it.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mechsim::host {

// How an axis gives its values. A grid axis (values, linspace, logspace, cases) has a fixed list;
// a random axis (uniform, normal, disc) draws one value per sample (disc: a point, two values).
enum class AxisKind { values, linspace, logspace, uniform, normal, cases, disc };

struct SweepAxis {
  AxisKind kind = AxisKind::values;
  // The parameters it sets, as `--set` names them ("ctrl.kp", "plant.start.alpha_deg"): one, or a
  // column each of a cases CSV.
  std::vector<std::string> parameters;
  // Grid: one row per point, a value per parameter. uniform: {{low, high}}; normal: {{mean, sd}};
  // disc: {{centre 1, centre 2, radius}}, the two parameters drawn uniformly over the disc.
  std::vector<std::vector<double>> rows;
  std::string where;
  bool random() const noexcept { return kind == AxisKind::uniform || kind == AxisKind::normal || kind == AxisKind::disc; }
};

enum class MetricKind { max, min, max_abs, final, mean, rms, integral };
const char* toString(MetricKind kind) noexcept;  // as in the sweep file: "max_abs"

struct MetricSpec {
  std::string name;
  MetricKind kind = MetricKind::max;
  std::string target;  // "component.variable" or "component.port"
  std::string where;
};

enum class Keep { metrics, all };

struct Sweep {
  std::filesystem::path file;
  std::string text;                  // the sweep file as read
  std::filesystem::path scenario;    // the base scenario, relative to the sweep file's folder (resolved)
  std::string scenarioWhere;
  std::optional<std::string> stop;   // overrides the scenario's stop, as `--stop` does
  std::string stopWhere;
  std::vector<SweepAxis> axes;
  std::size_t samples = 0;           // > 0 exactly when an axis is random
  std::uint64_t seed = 0;
  std::vector<MetricSpec> metrics;
  Keep keep = Keep::metrics;
  std::filesystem::path output;      // the HDF5 file, relative to the working directory
};

// One variant of the base scenario.
struct SweepCase {
  std::size_t id = 0;          // 0-based, in expansion order
  std::vector<double> values;  // one per sweepParameters() entry
};

// Throws HostError naming file:line and the key. `fileName` is used in messages and to resolve the
// scenario and cases files.
Sweep parseSweep(const std::string& text, const std::filesystem::path& fileName);
Sweep loadSweep(const std::filesystem::path& file);

// Every varied parameter, axis by axis, in file order.
std::vector<std::string> sweepParameters(const Sweep& sweep);
// The grid points (first axis slowest) times the samples (fastest): point p, sample s is case
// p * samples + s. The samples are the same for every grid point and depend only on the seed.
std::vector<SweepCase> expandCases(const Sweep& sweep);
// The case as `--set` assignments ("ctrl.kp=400"), each value with 17 significant digits.
std::vector<std::string> caseAssignments(const Sweep& sweep, const SweepCase& c);

}  // namespace mechsim::host
