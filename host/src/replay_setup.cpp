#include <algorithm>
#include <cmath>
#include <set>

#include "mechsim/host/error.hpp"
#include "mechsim/host/replay.hpp"
#include "mechsim/value.hpp"

namespace mechsim::host {

namespace {

const VariableInfo* output(const ComponentInfo& info, const std::string& name) {
  for (const auto& v : info.variables)
    if (v.name == name && v.causality == Causality::output) return &v;
  return nullptr;
}

// The names of a port's x, y, z elements in m, or empty.
std::vector<std::string> pointPort(const ComponentInfo& info, const std::string& port) {
  std::vector<std::string> names;
  for (const char* axis : {".x", ".y", ".z"}) {
    const VariableInfo* v = output(info, port + axis);
    if (!v || v->unit != "m") return {};
    names.push_back(port + axis);
  }
  return names;
}

std::vector<std::string> prefixed(const std::string& instance, const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const auto& n : names) out.push_back(instance + "." + n);
  return out;
}

// The mechanism takes the component's parameter set and those of its parameters it knows (the others,
// such as start poses or tolerances, belong to the component alone).
void configure(Mechanism& m, const ComponentSpec& c, const ComponentInfo& info) {
  if (c.parameterSet)
    if (const Outcome o = m.useParameterSet(*c.parameterSet); !o)
      throw HostError(c.parameterSetWhere + ": replay of '" + c.name + "': " + o.message);
  for (const ParameterSpec& p : c.parameters) {
    const auto v = std::find_if(info.variables.begin(), info.variables.end(),
                                [&](const VariableInfo& x) { return x.name == p.name; });
    Value value;
    std::string why;
    if (v == info.variables.end() || v->type != VariableType::float64 || !parseValue(*v, p.text, value, why)) continue;
    (void)m.setParameter(p.name, std::get<double>(value) * (p.fromDegrees ? M_PI / 180.0 : 1.0));
  }
}

}  // namespace

ReplaySetup replaySetup(const Scenario& scenario, const PluginRegistry& plugins) {
  ReplaySetup s;
  for (const ComponentSpec& c : scenario.components) {
    if (c.kind == kFmuKind) continue;
    const Plugin* plugin = plugins.pluginForKind(c.kind);
    if (!plugin) continue;  // Diagram::build names the unknown kind
    const ComponentInfo info = plugins.createComponent(c.kind)->info();
    if (c.kind.rfind("trajectory.", 0) == 0)
      for (const Port& port : info.ports)
        if (port.causality == Causality::output)
          if (auto xyz = pointPort(info, port.name); !xyz.empty())
            s.desiredPaths.push_back({c.name + "." + port.name, prefixed(c.name, xyz)});
    if (!plugin->hasMechanism()) continue;
    std::shared_ptr<Mechanism> m = plugins.createMechanism(plugin->name());
    std::vector<std::string> coordinates;
    for (const Coordinate& q : m->description().positionCoordinates)
      if (output(info, q.name)) coordinates.push_back(q.name);
    if (coordinates.empty() || coordinates.size() != m->description().positionCoordinates.size()) continue;
    configure(*m, c, info);
    ReplayMechanism r{c.name, m, prefixed(c.name, coordinates), prefixed(c.name, pointPort(info, "zmp")), {}};
    if (!r.zmp.empty() && output(info, "zmp.defined")) r.zmpDefined = c.name + ".zmp.defined";
    s.mechanisms.push_back(std::move(r));
  }
  if (s.mechanisms.empty())
    throw HostError(scenario.file.string() + ": nothing to animate: no component outputs the joint coordinates of "
                                             "a mechanism (such as a plant)");
  return s;
}

std::vector<std::string> replayColumns(const ReplaySetup& setup) {
  std::vector<std::string> columns;
  for (const auto& m : setup.mechanisms) {
    columns.insert(columns.end(), m.coordinates.begin(), m.coordinates.end());
    columns.insert(columns.end(), m.zmp.begin(), m.zmp.end());
  }
  for (const auto& p : setup.desiredPaths) columns.insert(columns.end(), p.columns.begin(), p.columns.end());
  return columns;
}

void recordForReplay(Scenario& scenario, const ReplaySetup& setup, const PluginRegistry& plugins) {
  if (scenario.records.empty()) return;
  std::vector<std::string> needed = replayColumns(setup);
  for (const auto& m : setup.mechanisms)
    if (!m.zmpDefined.empty()) needed.push_back(m.zmpDefined);
  // What the list records already: whole components, variables, and the elements of its ports.
  std::set<std::string> listed;
  for (const auto& r : scenario.records) {
    listed.insert(r.target);
    const std::string instance = r.target.substr(0, r.target.find('.'));
    const auto c = std::find_if(scenario.components.begin(), scenario.components.end(),
                                [&](const ComponentSpec& x) { return x.name == instance; });
    if (c == scenario.components.end() || c->kind == kFmuKind || !plugins.pluginForKind(c->kind)) continue;
    const ComponentInfo info = plugins.createComponent(c->kind)->info();
    for (const Port& port : info.ports)
      if (instance + "." + port.name == r.target)
        for (ValueRef ref : port.elements)
          for (const auto& v : info.variables)
            if (v.valueRef == ref) listed.insert(instance + "." + v.name);
  }
  for (const auto& n : needed)
    if (!listed.count(n) && !listed.count(n.substr(0, n.find('.')))) scenario.records.push_back({n, "--animate"});
}

}  // namespace mechsim::host
