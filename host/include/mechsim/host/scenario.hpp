#pragma once
// A scenario file as written: experiment, components, connections, recorded outputs and output
// file (format in host/README.md). Parsing checks syntax and structure only; names are resolved
// against the components' variables when the Diagram is built. Every element keeps `where`
// ("file:line") so later errors can point at it.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mechsim::host {

struct Experiment {
  double start = 0.0;
  double stop = 0.0;
  double step = 0.0;       // communication step h > 0; (stop - start) must be a whole number of steps
  double tolerance = 1e-8; // relative tolerance handed to enterInitialization
  std::string where;
};

// The value stays text until the diagram is built: only the variable's type (Float64, Int64,
// Boolean, String, Enumeration) says how to read it.
struct ParameterSpec {
  std::string name;          // variable name, `_deg` suffix removed
  std::string text;          // as written: SI (degrees if fromDegrees), or an item name, true/false, ...
  bool fromDegrees = false;  // the key was `name_deg`
  std::string where;
};

// The kind that imports an FMU (`file:` names it) instead of taking a kind from a plugin.
inline constexpr const char* kFmuKind = "fmu";

// Where a component runs: in the host's process (the default), or in a worker process of its own
// that a crash or hang of the component cannot take down with the host (host/README.md).
enum class Isolation { inProcess, process };

struct ComponentSpec {
  std::string name;  // instance name: letters, digits, '_' (no '.', which separates it from variables)
  std::string kind;
  std::filesystem::path file;  // kind fmu: the FMU, relative to the scenario file's folder (as written)
  // An item of the component's `parameter_set` Enumeration, set before `parameters`.
  std::optional<std::string> parameterSet;
  std::string parameterSetWhere;
  std::vector<ParameterSpec> parameters;
  Isolation isolation = Isolation::inProcess;  // `isolation: in-process | process`
  std::string where;
};

// `from -> to`, each "component.variable" or "component.port".
struct ConnectionSpec {
  std::string from, to;
  std::string where;
  std::string text() const { return from + " -> " + to; }
};

// "component.variable", "component.port", or "component" (all of its outputs).
struct RecordSpec {
  std::string target;
  std::string where;
};

struct Scenario {
  std::filesystem::path file;
  Experiment experiment;
  std::vector<ComponentSpec> components;
  std::vector<ConnectionSpec> connections;
  std::vector<RecordSpec> records;  // empty: every output of every component
  std::string output;               // CSV path (relative to the working directory); may be empty
  std::string outputWhere;
};

// Throws HostError naming file:line and the element.
Scenario loadScenario(const std::filesystem::path& file);
// `fileName` is only used in messages.
Scenario parseScenario(const std::string& text, const std::string& fileName);

// The FMU of a `kind: fmu` component: its `file`, relative to the scenario file's folder.
std::filesystem::path fmuFile(const Scenario& scenario, const ComponentSpec& component);

// The variable a parameter key sets: the key without its `_deg` suffix (a value in degrees).
std::string parameterVariable(const std::string& key);

// Applies `--set comp.param=value` (value as in the file: SI, degrees for a `_deg` key, an item name,
// true/false). Throws HostError.
void applyOverride(Scenario& scenario, const std::string& assignment);
// Applies `--stop T`: ends the run at T s instead of experiment.stop (e.g. a quick look at a long
// scenario). T must be after the start and a whole number of steps from it. Throws HostError.
void applyStop(Scenario& scenario, const std::string& stopText);

}  // namespace mechsim::host
