#pragma once
// FMUs as host components (fmi/README.md, "Import"): an FMI 3.0 or 2.0 Co-Simulation FMU unzipped into
// a private temporary folder, its modelDescription.xml read, its binary for x86_64 Linux loaded and
// instantiated, and the whole presented as a mechsim::Component. The folder and the binary belong to
// the component: they go when it is destroyed, or at once if opening fails.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mechsim/component.hpp"
#include "mechsim/fmi/import/fmu_description.hpp"
#include "mechsim/fmi/import/fmu_error.hpp"

namespace mechsim::fmi {

// One message of an FMU's logger callback.
struct FmuLogMessage {
  const std::string& instance;  // the instance name the host gave (the scenario's component name)
  Status status;
  const std::string& category;
  const std::string& message;
};
// Where logger messages go. Called on whichever thread steps the instance: it must be thread-safe.
using FmuLog = std::function<void(const FmuLogMessage&)>;

// How an FMU is imported. The defaults are the host's; the conformance kit (conformance/)
// changes them to see what the FMU itself does.
struct ImportOptions {
  // false: every call goes to the FMU as it is, also one the FMI state machine forbids or a NaN value,
  // so that the FMU's own refusal is seen instead of the host's.
  bool guardCalls = true;
  // Instantiate with this token instead of modelDescription.xml's (empty: the XML's).
  std::string instantiationToken;
};

struct ImportedFmu {
  std::shared_ptr<Component> component;  // instantiated; parameters and inputs at their start values
  FmuDescription description;
};

// Variables the host ignores (FmuDescription::ignored) are counted and named in one warning to `log`
// (category "mechsim"). Throws FmuError naming the file and the element: not a zip, no modelDescription.xml, malformed XML,
// an unsupported FMI version or interface type, no binary for this platform, a missing function, a
// version the binary disagrees with, instantiation returning NULL (with what the FMU logged).
ImportedFmu importFmu(const std::filesystem::path& fmu, const std::string& instanceName, const FmuLog& log = {},
                      const ImportOptions& options = {});

// modelDescription.xml and which binaries an FMU holds, without loading any (`mechsim describe`).
struct FmuInspection {
  FmuDescription description;
  std::string binary;                  // binaries/<platform>/<modelIdentifier>.so
  bool hasBinary = false;              // ... for this platform
  std::vector<std::string> platforms;  // the folders under binaries/
};
FmuInspection inspectFmu(const std::filesystem::path& fmu);

}  // namespace mechsim::fmi
