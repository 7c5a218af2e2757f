#pragma once
// What the host reads from an FMU's modelDescription.xml (FMI 3.0 or 2.0, Co-Simulation).
//
// Variables become a ComponentInfo (kind = modelName, no ports: FMI has none). Only Float64 (3.0) /
// Real (2.0) scalars are exchanged, as in the Component contract; every other variable (other types,
// arrays, structural parameters, clocks) is listed in `ignored` and cannot be connected, set or
// recorded. Causality and variability are mapped onto the contract's: calculatedParameter -> local,
// constant -> fixed, discrete -> continuous, initial approx -> exact; the independent variable is
// left out. An output's `dependsOn` comes from ModelStructure; an output without a `dependencies`
// attribute (or not listed) depends on every input, the standard's default.
#include <optional>
#include <string>
#include <vector>

#include "mechsim/component.hpp"

namespace mechsim::fmi {

struct IgnoredVariable {
  std::string name;
  std::string type;    // e.g. "Int32", "Boolean", "Float64 array"
  std::string reason;  // why the host cannot exchange it
};

struct FmuDescription {
  int fmiVersion = 3;         // 3 or 2
  std::string fmiVersionText; // as written, e.g. "3.0"
  std::string modelName, description, version, generationTool, generationDateAndTime;
  std::string instantiationToken;  // instantiationToken (3.0) / guid (2.0)
  std::string modelIdentifier;     // of the CoSimulation element: the binary's name
  bool hasModelExchange = false, hasScheduledExecution = false;
  bool canHandleVariableStepSize = false, canGetAndSetState = false, canSerializeState = false;
  bool hasEventMode = false;  // 3.0: the host never uses event mode (eventModeUsed = false)
  bool needsExecutionTool = false;
  std::optional<double> startTime, stopTime, tolerance, stepSize;  // DefaultExperiment
  ComponentInfo info;
  std::vector<IgnoredVariable> ignored;
};

// Parses `xml`; `source` names it in messages ("FMU 'x.fmu': modelDescription.xml"). Throws
// FmuError with source:line, the element and the reason: malformed XML, an FMI version other than
// 3.x / 2.0, no CoSimulation element (Model Exchange or Scheduled Execution only), missing or invalid
// attributes, duplicate value references, dependencies naming no variable.
FmuDescription parseModelDescription(const std::string& xml, const std::string& source);

// "x86_64-linux" (3.0) or "linux64" (2.0): the binaries/ folder for this platform.
const char* platformFolder(int fmiVersion) noexcept;

}  // namespace mechsim::fmi
