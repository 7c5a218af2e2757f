#pragma once
// The FMU-specific checks (fmu_runner.hpp runs them with the component checks). Each takes the FMU
// file; what the standard requires is cited in each check's source.
#include <string>

#include "mechsim/conformance/component_checks.hpp"
#include "mechsim/conformance/result.hpp"

namespace mechsim::conformance {

// fmu.archive: a zip archive whose entries are stored or deflated, unencrypted, with relative names;
// modelDescription.xml at the root; the binary at binaries/x86_64-linux/<id>.so (FMI 3.0) or
// binaries/linux64/<id>.so (FMI 2.0).
Finding checkFmuArchive(const std::string& fmu);
// fmu.xml: modelDescription.xml is well-formed, of FMI 3.x or 2.0, with modelName, the
// instantiationToken / guid, a CoSimulation element whose modelIdentifier is a C identifier,
// ModelVariables of known types with names and 32-bit value references, and ModelStructure.
Finding checkFmuXml(const std::string& fmu);
// fmu.variables: unique names; causality, variability and initial of each variable in the
// combinations the standard allows; start given exactly where required; one independent variable at most.
Finding checkFmuVariables(const std::string& fmu);
// fmu.value_references: FMI 3.0: unique over all variables; FMI 2.0: unique per base type except
// for aliases, of which at most one has a start value.
Finding checkFmuValueReferences(const std::string& fmu);
// fmu.units: every unit a variable or a type definition uses is defined in UnitDefinitions (once),
// display units belong to their unit, declared types exist.
Finding checkFmuUnits(const std::string& fmu);
// fmu.model_structure: every output listed once as an output, nothing else; entries and their
// dependencies refer to existing variables; dependenciesKind matches; initial unknowns complete.
Finding checkFmuModelStructure(const std::string& fmu);
// fmu.functions: the binary loads and exports every function of the standard's list
// (mechsim/fmi/function_names.hpp).
Finding checkFmuFunctions(const std::string& fmu);
// fmu.token: instantiating with a wrong instantiationToken / guid fails.
Finding checkFmuToken(const std::string& fmu);
// fmu.lifecycle: each call the FMI state machine forbids, made on a fresh instance in that state
// with nothing of the host in between, returns an error status.
Finding checkFmuLifecycle(const ComponentFactory& unguarded);
// fmu.invalid_values: NaN and ±Inf parameters and inputs, each on a fresh instance, are refused by
// the FMU itself.
Finding checkFmuInvalidValues(const ComponentFactory& unguarded);

}  // namespace mechsim::conformance
