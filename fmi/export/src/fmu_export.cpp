#include "mechsim/fmi/fmu_export.hpp"

#include <cctype>
#include <cfloat>
#include <ctime>

#include "mechsim/fmi/defaults.hpp"
#include "mechsim/fmi/fmu_archive.hpp"
#include "mechsim/fmi/instantiation_token.hpp"
#include "mechsim/fmi/model_description.hpp"
#include "mechsim/fmi/plugin_bundle.hpp"
#include "mechsim/host/variable_lookup.hpp"
#include "mechsim/value.hpp"

namespace mechsim::fmi {

namespace fs = std::filesystem;

namespace {

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string platformFolder(int fmiVersion) { return fmiVersion == 3 ? "x86_64-linux" : "linux64"; }

// A named set is an item of the kind's `parameter_set` Enumeration (host/README.md).
ParameterValue parameterSet(const ComponentInfo& info, const std::string& name) {
  const std::string self = "--parameter-set " + name + ": kind '" + info.kind + "'";
  const VariableInfo* v = host::findVariable(info, "parameter_set");
  if (v == nullptr || v->causality != Causality::parameter || v->type != VariableType::enumeration)
    throw ExportError(self + " has no 'parameter_set' parameter, so it takes no named parameter set");
  const EnumerationItem* item = findItem(*v, name);
  if (item == nullptr) throw ExportError(self + ": unknown parameter set (sets: " + itemNames(*v) + ")");
  return {v->valueRef, item->value};
}

ParameterValue assignment(const ComponentInfo& info, const std::string& text) {
  const std::string self = "--set " + text;
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw ExportError(self + ": expected parameter=value");
  const std::string name = text.substr(0, eq);
  const std::string valueText = text.substr(eq + 1);
  const VariableInfo* v = host::findVariable(info, name);
  if (v == nullptr) throw ExportError(self + ": kind '" + info.kind + "' has no variable '" + name + "'");
  if (v->causality != Causality::parameter && v->causality != Causality::input)
    throw ExportError(self + ": '" + name + "' is an " + toString(v->causality) +
                      "; only parameters and input start values can be set");
  ParameterValue p{v->valueRef, 0.0};
  std::string why;
  if (!parseValue(*v, valueText, p.value, why)) throw ExportError(self + ": " + why);
  return p;
}

// Sets the values on a fresh instance and initialises it, so a value the component refuses is an
// export error and not a failure in someone else's importer.
void probe(Component& c, const std::vector<ParameterValue>& parameters) {
  for (const auto& p : parameters) {
    const VariableInfo& v = *host::findVariable(c.info(), p.valueRef);
    if (!succeeded(setValue(c, v, p.value)))
      throw ExportError("'" + v.name + "' = " + valueText(v, p.value) + " refused: " + c.lastMessage());
  }
  if (!succeeded(c.enterInitialization(kDefaultTolerance, kDefaultStartTime, DBL_MAX)))
    throw ExportError("the parameter values are refused at initialisation: " + c.lastMessage());
}

}  // namespace

std::string modelIdentifier(const std::string& kind) {
  std::string id;
  for (char c : kind) id += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (id.empty() || std::isdigit(static_cast<unsigned char>(id[0]))) id = "_" + id;
  return id;
}

ExportResult exportFmu(const host::PluginRegistry& plugins, const ExportOptions& o) {
  if (o.fmiVersion != 2 && o.fmiVersion != 3)
    throw ExportError("--fmi-version " + std::to_string(o.fmiVersion) + ": must be 3 or 2");
  std::shared_ptr<Component> component;
  try {
    component = plugins.createComponent(o.kind);
  } catch (const host::PluginLoadError& e) {
    throw ExportError(e.what());
  }
  const host::Plugin& plugin = *plugins.pluginForKind(o.kind);
  const ComponentInfo& info = component->info();

  std::vector<ParameterValue> parameters;
  if (o.parameterSet) parameters.push_back(parameterSet(info, *o.parameterSet));
  for (const auto& a : o.assignments) parameters.push_back(assignment(info, a));
  probe(*component, parameters);

  ExportResult result;
  result.modelIdentifier = modelIdentifier(o.kind);
  result.instantiationToken = instantiationToken(o.fmiVersion, info, plugin.name(), plugin.version(), parameters);

  const fs::path binary = o.binaryFolder / ("libmechsim_fmu" + std::to_string(o.fmiVersion) + ".so");
  std::error_code ec;
  if (!fs::is_regular_file(binary, ec)) throw ExportError("FMU binary '" + binary.string() + "' not found (a build of the `mechsim` target alone, as "
                      "scripts/demo.sh makes, leaves it out: build `mechsim_fmu" + std::to_string(o.fmiVersion) +
                      "` or everything)");
  PluginBundle bundle;
  try {
    bundle = collectBundle(plugin.file());
  } catch (const std::runtime_error& e) {
    throw ExportError(e.what());
  }

  ModelDescriptionInput md;
  md.fmiVersion = o.fmiVersion;
  md.info = &info;
  md.modelIdentifier = result.modelIdentifier;
  md.pluginName = plugin.name();
  md.pluginVersion = plugin.version();
  md.parameters = parameters;
  md.instantiationToken = result.instantiationToken;
  md.generationDateAndTime = utcNow();

  FmuManifest manifest;
  manifest.kind = o.kind;
  manifest.plugin = bundle.plugin.filename().string();
  manifest.parameters = parameters;
  const std::string resources = std::string("resources/") + kManifestFolder + "/";
  std::vector<ArchiveEntry> entries;
  try {
    entries.push_back({"modelDescription.xml", modelDescription(md), {}});
  } catch (const std::invalid_argument& e) {
    throw ExportError(e.what());
  }
  entries.push_back({"binaries/" + platformFolder(o.fmiVersion) + "/" + result.modelIdentifier + ".so", "", binary});
  for (const auto& library : bundle.libraries) {
    const std::string name = library.filename().string();
    manifest.libraries.push_back(name);
    result.bundledLibraries.push_back(name);
    entries.push_back({resources + name, "", library});
  }
  entries.push_back({resources + manifest.plugin, "", bundle.plugin});
  entries.push_back({resources + kManifestFile, formatManifest(manifest), {}});
  try {
    writeArchive(o.output, entries);
  } catch (const std::runtime_error& e) {
    throw ExportError(e.what());
  }
  return result;
}

}  // namespace mechsim::fmi
