// fmu.functions and fmu.token: the FMU's binary for x86_64 Linux.
#include <dlfcn.h>

#include "fmu_xml.hpp"
#include "mechsim/conformance/fmu_checks.hpp"
#include "mechsim/conformance/isolation.hpp"
#include "mechsim/fmi/function_names.hpp"
#include "mechsim/fmi/import/fmu_unzip.hpp"
#include "mechsim/fmi/import/imported_fmu.hpp"
#include "mechsim/fmi/import/temporary_folder.hpp"
#include "text.hpp"

namespace mechsim::conformance {

Finding checkFmuFunctions(const std::string& fmu) {
  FmuXml xml;
  if (auto e = readFmuXml(fmu, xml); !e.empty()) return failed(e);
  const XMLElement* cs = xml.root->FirstChildElement("CoSimulation");
  if (xml.fmiVersion == 0 || cs == nullptr || cs->Attribute("modelIdentifier") == nullptr)
    return failed("modelDescription.xml names no binary (fmiVersion, CoSimulation modelIdentifier)");
  const std::string binary = std::string("binaries/") + (xml.fmiVersion == 3 ? "x86_64-linux/" : "linux64/") +
                             cs->Attribute("modelIdentifier") + ".so";
  progress("unzipping and loading " + binary);
  fmi::TemporaryFolder folder;
  fmi::unzipFmu(fmu, folder.path());
  // RTLD_LAZY: only the exported symbols are asked about, nothing is called.
  void* handle = ::dlopen((folder.path() / binary).c_str(), RTLD_LAZY | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = ::dlerror();
    return failed(binary + " cannot be loaded: " + (why ? why : "dlopen failed"));
  }
  const auto& required = fmi::requiredFunctions(xml.fmiVersion);
  std::vector<std::string> missing;
  for (const auto& name : required)
    if (::dlsym(handle, name.c_str()) == nullptr) missing.push_back(name);
  ::dlclose(handle);
  if (!missing.empty())
    return failed(binary + " does not export " + std::to_string(missing.size()) + " of the " +
                  std::to_string(required.size()) + " FMI " + (xml.fmiVersion == 3 ? "3.0" : "2.0") +
                  " functions the standard requires: " + joinProblems(missing, 12));
  return passed(binary + " exports all " + std::to_string(required.size()) + " FMI " +
                (xml.fmiVersion == 3 ? "3.0 functions (every interface type)" : "2.0 common and Co-Simulation functions"));
}

Finding checkFmuToken(const std::string& fmu) {
  const fmi::FmuInspection inspection = fmi::inspectFmu(fmu);
  const std::string& token = inspection.description.instantiationToken;
  const char* what = inspection.description.fmiVersion == 3 ? "instantiationToken" : "guid";
  // The right token with one character changed: a token of the same form, as an outdated binary would have.
  std::string wrong = token.empty() ? std::string("x") : token;
  wrong[wrong.size() / 2] = wrong[wrong.size() / 2] == '0' ? '1' : '0';
  progress(std::string("instantiating with the wrong ") + what + " '" + wrong + "'");
  fmi::ImportOptions options;
  options.instantiationToken = wrong;
  try {
    const fmi::ImportedFmu imported = fmi::importFmu(fmu, "token_check", {}, options);
  } catch (const fmi::FmuError& e) {
    const std::string message = e.what();
    if (message.find("returned NULL") != std::string::npos)
      return passed(std::string("instantiation with the wrong ") + what + " '" + wrong + "' refused (NULL)");
    return failed(std::string("instantiating with the wrong ") + what + " failed otherwise than by NULL: " + message);
  }
  return failed(std::string("the binary instantiated with the wrong ") + what + " '" + wrong + "' (modelDescription.xml: '" +
                token + "'); it must refuse a " + what + " that is not its own");
}

}  // namespace mechsim::conformance
