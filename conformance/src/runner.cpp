#include "mechsim/conformance/runner.hpp"

#include <algorithm>
#include <cctype>

#include "mechsim/conformance/component_checks.hpp"
#include "mechsim/conformance/mechanism_checks.hpp"
#include "mechsim/host/plugin_loader.hpp"
#include "session.hpp"

namespace mechsim::conformance {

namespace {

struct Check {
  std::string name;
  std::vector<std::string> prerequisites;  // checks on the same subject that must pass first
};

// Order matters: prerequisites come first.
const std::vector<Check>& componentChecks() {
  static const std::vector<Check> checks = {
      {"component.instantiate", {}},
      {"component.metadata", {"component.instantiate"}},
      {"component.lifecycle", {"component.instantiate"}},
      {"component.run", {"component.instantiate"}},
      {"component.getters", {"component.run"}},
      {"component.determinism", {"component.getters"}},
      {"component.long_horizon", {"component.determinism"}},
      {"component.independence", {"component.run"}},
      {"component.threads", {"component.independence"}},
      {"component.invalid_values", {"component.run"}},
      {"component.feedthrough", {"component.run"}},
      {"component.step_size", {"component.run"}},
      {"component.step_honoured", {"component.run"}},
  };
  return checks;
}

const std::vector<Check>& mechanismChecks() {
  static const std::vector<Check> checks = {
      {"mechanism.description", {}},
      {"ik.closure", {"mechanism.description"}},
      {"ik.velocity", {"ik.closure"}},
      {"ik.acceleration", {"ik.closure"}},
      {"ik.unreachable", {"mechanism.description"}},
      {"dynamics.inverse_forward", {"ik.closure"}},
      {"dynamics.virtual_power", {"ik.closure"}},
      {"dynamics.constraint_drift", {"ik.closure"}},
  };
  return checks;
}

Finding runComponentCheck(const std::string& name, const ComponentFactory& make, const std::string& kind) {
  if (name == "component.instantiate") return checkInstantiate(make, kind);
  if (name == "component.metadata") return checkMetadata(make);
  if (name == "component.lifecycle") return checkLifecycle(make);
  if (name == "component.run") return checkStandardRun(make);
  if (name == "component.getters") return checkGetters(make);
  if (name == "component.determinism") return checkDeterminism(make);
  if (name == "component.long_horizon") return checkLongHorizon(make);
  if (name == "component.independence") return checkIndependence(make);
  if (name == "component.threads") return checkThreads(make);
  if (name == "component.invalid_values") return checkInvalidValues(make);
  if (name == "component.feedthrough") return checkFeedthrough(make);
  if (name == "component.step_size") return checkStepSize(make);
  return checkStepHonoured(make);
}

Finding runMechanismCheck(const std::string& name, const MechanismFactory& make) {
  if (name == "mechanism.description") return checkDescription(make);
  if (name == "ik.closure") return checkIkClosure(make);
  if (name == "ik.velocity") return checkIkVelocity(make);
  if (name == "ik.acceleration") return checkIkAcceleration(make);
  if (name == "ik.unreachable") return checkIkUnreachable(make);
  if (name == "dynamics.inverse_forward") return checkInverseForward(make);
  if (name == "dynamics.virtual_power") return checkVirtualPower(make);
  return checkConstraintDrift(make);
}

// X.Y.Z with an optional -pre-release or +build suffix (SemVer 2.0 core syntax). Hand-written:
// GCC 12's <regex> trips -Wmaybe-uninitialized under the sanitizer build.
bool isSemanticVersion(const std::string& v) {
  std::size_t i = 0;
  for (int part = 0; part < 3; ++part) {
    const std::size_t begin = i;
    while (i < v.size() && std::isdigit(static_cast<unsigned char>(v[i]))) ++i;
    if (i == begin) return false;
    if (part < 2 && (i == v.size() || v[i++] != '.')) return false;
  }
  if (i == v.size()) return true;
  if ((v[i] != '-' && v[i] != '+') || i + 1 == v.size()) return false;
  for (++i; i < v.size(); ++i)
    if (!std::isalnum(static_cast<unsigned char>(v[i])) && v[i] != '.' && v[i] != '-') return false;
  return true;
}

// plugin.descriptor: the host's loader accepts the file (entry point, ABI major, kind table), and the
// descriptor names a semantic version and offers at least one kind or a mechanism.
Finding checkDescriptor(const std::string& file) {
  std::shared_ptr<const host::Plugin> plugin;
  try {
    plugin = host::Plugin::load(file);
  } catch (const std::exception& e) {
    return failed(e.what());
  }
  const PluginDescriptor& d = plugin->descriptor();
  if (!isSemanticVersion(d.version))
    return failed("plugin '" + plugin->name() + "': version '" + d.version + "' is not a semantic version (X.Y.Z)");
  if (d.kindCount == 0 && d.createMechanism == nullptr)
    return failed("plugin '" + plugin->name() + "' offers no component kind and no mechanism");
  std::string kinds;
  for (std::uint32_t i = 0; i < d.kindCount; ++i) {
    if (d.kinds[i].description == nullptr || *d.kinds[i].description == '\0')
      return failed("plugin '" + plugin->name() + "': kind '" + d.kinds[i].name + "' has no description");
    kinds += (i ? ", " : "") + std::string(d.kinds[i].name);
  }
  return passed("plugin '" + plugin->name() + "' " + d.version + ", ABI " + std::to_string(d.abiMajor) + "." +
                std::to_string(d.abiMinor) + ", kinds: " + (kinds.empty() ? "none" : kinds) +
                (d.createMechanism ? "; mechanism" : ""));
}

}  // namespace

std::vector<std::string> checkNames() {
  std::vector<std::string> names = {"plugin.descriptor"};
  for (const auto& c : componentChecks()) names.push_back(c.name);
  for (const auto& c : mechanismChecks()) names.push_back(c.name);
  return names;
}

Report runPlugin(const std::string& pluginFile, const RunOptions& options, const ResultSink& sink) {
  Report report;
  report.plugin = pluginFile;
  Session session(report, options, sink);
  if (!session.run("plugin.descriptor", "plugin", {}, [&] { return checkDescriptor(pluginFile); })) return report;

  const auto plugin = host::Plugin::load(pluginFile);
  const PluginDescriptor& d = plugin->descriptor();
  for (std::uint32_t i = 0; options.components && i < d.kindCount; ++i) {
    const std::string kind = d.kinds[i].name;
    if (!options.kinds.empty() && std::find(options.kinds.begin(), options.kinds.end(), kind) == options.kinds.end())
      continue;
    const ComponentFactory make = [plugin, kind] { return plugin->createComponent(kind); };
    for (const auto& c : componentChecks())
      session.run(c.name, kind, c.prerequisites, [&] { return runComponentCheck(c.name, make, kind); });
  }
  if (options.mechanism && plugin->hasMechanism()) {
    const MechanismFactory make = [plugin] { return plugin->createMechanism(); };
    for (const auto& c : mechanismChecks())
      session.run(c.name, "mechanism", c.prerequisites, [&] { return runMechanismCheck(c.name, make); });
  }
  return report;
}

}  // namespace mechsim::conformance
