#pragma once
// The instantiation token (FMI 3.0) / guid (FMI 2.0) of an exported FMU: a 128-bit hash of everything
// modelDescription.xml says about the component (FMI version, kind, plugin name and version, every
// variable's attributes and start value after the export-time parameters). export-fmu writes it into
// the XML; the FMU binary recomputes it from the component it loads and refuses a different one.
#include <string>
#include <vector>

#include "mechsim/component.hpp"
#include "mechsim/fmi/manifest.hpp"

namespace mechsim::fmi {

// "{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}"
std::string instantiationToken(int fmiVersion, const ComponentInfo& info, const std::string& pluginName,
                               const std::string& pluginVersion, const std::vector<ParameterValue>& parameters);

// The start value modelDescription.xml gives variable `v`: the export-time value if there is one.
Value startValue(const VariableInfo& v, const std::vector<ParameterValue>& parameters);

}  // namespace mechsim::fmi
