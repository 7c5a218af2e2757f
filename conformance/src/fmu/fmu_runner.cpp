#include "mechsim/conformance/fmu_runner.hpp"

#include "../session.hpp"
#include "mechsim/conformance/fmu_checks.hpp"
#include "mechsim/fmi/import/imported_fmu.hpp"

namespace mechsim::conformance {

namespace {

struct FmuCheck {
  std::string name;
  std::vector<std::string> prerequisites;
};

// Order matters: prerequisites come first. The component checks are the plugin kit's where FMI
// allows the same calls; lifecycle and invalid values have FMU versions (fmu_call_checks.cpp).
const std::vector<FmuCheck>& fmuChecks() {
  static const std::vector<FmuCheck> checks = {
      {"fmu.archive", {}},
      {"fmu.xml", {"fmu.archive"}},
      {"fmu.variables", {"fmu.xml"}},
      {"fmu.value_references", {"fmu.xml"}},
      {"fmu.units", {"fmu.xml"}},
      {"fmu.model_structure", {"fmu.xml"}},
      {"fmu.functions", {"fmu.xml"}},
      {"component.instantiate", {"fmu.functions"}},
      {"fmu.token", {"component.instantiate"}},
      {"fmu.lifecycle", {"component.instantiate"}},
      {"component.run", {"component.instantiate"}},
      {"component.getters", {"component.run"}},
      {"component.determinism", {"component.getters"}},
      {"component.long_horizon", {"component.determinism"}},
      {"component.independence", {"component.run"}},
      {"component.threads", {"component.independence"}},
      {"fmu.invalid_values", {"component.run"}},
      {"component.feedthrough", {"component.run"}},
      {"component.step_size", {"component.run"}},
      {"component.step_honoured", {"component.run"}},
  };
  return checks;
}

ComponentFactory importer(const std::string& fmu, bool guardCalls) {
  return [fmu, guardCalls]() -> std::shared_ptr<Component> {
    fmi::ImportOptions options;
    options.guardCalls = guardCalls;
    return fmi::importFmu(fmu, "conformance", {}, options).component;
  };
}

Finding runCheck(const std::string& name, const std::string& fmu) {
  const ComponentFactory make = importer(fmu, true), unguarded = importer(fmu, false);
  if (name == "fmu.archive") return checkFmuArchive(fmu);
  if (name == "fmu.xml") return checkFmuXml(fmu);
  if (name == "fmu.variables") return checkFmuVariables(fmu);
  if (name == "fmu.value_references") return checkFmuValueReferences(fmu);
  if (name == "fmu.units") return checkFmuUnits(fmu);
  if (name == "fmu.model_structure") return checkFmuModelStructure(fmu);
  if (name == "fmu.functions") return checkFmuFunctions(fmu);
  if (name == "component.instantiate") return checkInstantiate(make, fmi::inspectFmu(fmu).description.modelName);
  if (name == "fmu.token") return checkFmuToken(fmu);
  if (name == "fmu.lifecycle") return checkFmuLifecycle(unguarded);
  if (name == "component.run") return checkStandardRun(make);
  if (name == "component.getters") return checkGetters(make);
  if (name == "component.determinism") return checkDeterminism(make);
  if (name == "component.long_horizon") return checkLongHorizon(make);
  if (name == "component.independence") return checkIndependence(make);
  if (name == "component.threads") return checkThreads(make);
  if (name == "fmu.invalid_values") return checkFmuInvalidValues(unguarded);
  if (name == "component.feedthrough") return checkFeedthrough(make);
  if (name == "component.step_honoured") return checkStepHonoured(make);
  // Varying steps where the FMU declares it can; FMI leaves other step sizes undefined rather than
  // requiring a refusal, so a fixed-step FMU is not tried with one.
  if (!make()->info().canHandleVariableStepSize)
    return skipped("canHandleVariableCommunicationStepSize is false: FMI leaves a varying step undefined");
  return checkStepSize(make);
}

}  // namespace

std::vector<std::string> fmuCheckNames() {
  std::vector<std::string> names;
  for (const auto& c : fmuChecks()) names.push_back(c.name);
  return names;
}

Report runFmu(const std::string& fmuFile, const RunOptions& options, const ResultSink& sink) {
  Report report;
  report.plugin = fmuFile;
  Session session(report, options, sink);
  for (const auto& c : fmuChecks())
    session.run(c.name, "fmu", c.prerequisites, [&] { return runCheck(c.name, fmuFile); });
  return report;
}

FmuRunner fmuRunner() { return {runFmu, fmuCheckNames()}; }

}  // namespace mechsim::conformance
