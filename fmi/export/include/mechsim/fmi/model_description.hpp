#pragma once
// modelDescription.xml of an exported Co-Simulation FMU, FMI 3.0 or FMI 2.0, written with tinyxml2.
#include <string>
#include <vector>

#include "mechsim/component.hpp"
#include "mechsim/fmi/manifest.hpp"

namespace mechsim::fmi {

struct ModelDescriptionInput {
  int fmiVersion = 3;
  const ComponentInfo* info = nullptr;
  std::string modelIdentifier;
  std::string pluginName, pluginVersion;
  std::vector<ParameterValue> parameters;  // export-time values: the start values in the XML
  std::string instantiationToken;
  std::string generationDateAndTime;  // ISO 8601, UTC
};

// The value reference of the independent variable `time`: the one after the component's last.
ValueRef timeValueReference(const ComponentInfo& info);

// Throws std::invalid_argument naming the variable whose unit has no SI definition.
std::string modelDescription(const ModelDescriptionInput& input);

}  // namespace mechsim::fmi
