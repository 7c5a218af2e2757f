#include "mechsim/host/sweep_case.hpp"

#include <chrono>
#include <cstdio>
#include <limits>
#include <set>

#include "mechsim/host/diagram.hpp"
#include "mechsim/host/error.hpp"
#include "mechsim/host/master.hpp"
#include "mechsim/host/variable_lookup.hpp"
#include "yaml_reader.hpp"

namespace mechsim::host {

namespace {

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (unsigned char c : text) hash = (hash ^ c) * 0x100000001b3ull;
  return hash;
}

// The recorded columns of a metric's target: a variable, or every element of a port.
std::vector<std::size_t> targetColumns(const Diagram& diagram, const MetricSpec& m) {
  const auto dot = m.target.find('.');
  const std::string component = m.target.substr(0, dot), element = m.target.substr(dot + 1);
  for (std::size_t i = 0; i < diagram.instances().size(); ++i) {
    if (diagram.instances()[i].name != component) continue;
    const ComponentInfo& info = diagram.instances()[i].component->info();
    std::vector<ValueRef> refs;
    if (const Port* p = findPort(info, element)) refs = p->elements;
    else if (const VariableInfo* v = findVariable(info, element)) refs = {v->valueRef};
    std::vector<std::size_t> columns;
    for (ValueRef ref : refs)
      for (std::size_t k = 0; k < diagram.recorded().size(); ++k)
        if (diagram.recorded()[k].instance == i && diagram.recorded()[k].ref == ref) {
          columns.push_back(k);
          break;
        }
    if (!refs.empty() && columns.size() == refs.size()) return columns;
  }
  // caseScenario records every target, so the diagram has resolved it (or refused to build).
  throw HostError(m.where + ": metric '" + m.name + "': '" + m.target + "' is not recorded");
}

}  // namespace

const char* toString(CaseStatus status) noexcept {
  switch (status) {
    case CaseStatus::ok: return "ok";
    case CaseStatus::failed: return "failed";
    case CaseStatus::missing: return "missing";
  }
  return "?";
}

SweepBase loadSweepBase(const Sweep& sweep) {
  SweepBase base;
  base.text = readYamlFile(sweep.scenario, "scenario file");
  base.scenario = parseScenario(base.text, sweep.scenario.string());
  base.scenario.file = sweep.scenario;
  return base;
}

std::string caseHash(const Sweep& sweep, const SweepBase& base, const SweepCase& c) {
  std::string key = base.text;
  key += "\n--stop " + sweep.stop.value_or("(scenario)");
  key += sweep.keep == Keep::all ? "\n--keep all" : "\n--keep metrics";
  for (const auto& m : sweep.metrics) key += "\n--metric " + m.name + " " + std::to_string(static_cast<int>(m.kind)) + " " + m.target;
  for (const auto& a : caseAssignments(sweep, c)) key += "\n--set " + a;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(key)));
  return hex;
}

Scenario sweepScenario(const Sweep& sweep, const SweepBase& base) {
  Scenario s = base.scenario;
  if (sweep.stop) {
    try {
      applyStop(s, *sweep.stop);
    } catch (const HostError& e) {
      throw HostError(sweep.stopWhere + ": stop: " + e.what());
    }
  }
  if (!s.records.empty()) {  // an empty list records every output, the targets included
    std::set<std::string> recorded;
    for (const auto& r : s.records) recorded.insert(r.target);
    for (const auto& m : sweep.metrics)
      if (recorded.insert(m.target).second) s.records.push_back({m.target, m.where});
  }
  return s;
}

Scenario caseScenario(const Sweep& sweep, const SweepBase& base, const SweepCase& c) {
  Scenario s = sweepScenario(sweep, base);
  for (const auto& a : caseAssignments(sweep, c)) applyOverride(s, a);
  return s;
}

void validateSweep(const Sweep& sweep, const SweepBase& base, const PluginRegistry& plugins) {
  const Diagram diagram = Diagram::build(sweepScenario(sweep, base), plugins);
  for (const auto& axis : sweep.axes)
    for (const auto& name : axis.parameters) {
      const auto dot = name.find('.');
      const std::string component = name.substr(0, dot);
      const std::string key = parameterVariable(name.substr(dot + 1));
      const Instance* instance = nullptr;
      for (const auto& in : diagram.instances())
        if (in.name == component) instance = &in;
      const std::string self = axis.where + ": vary: '" + name + "'";
      if (!instance) throw HostError(self + ": no component '" + component + "' in " + sweep.scenario.string());
      const VariableInfo* v = findVariable(instance->component->info(), key);
      if (!v || v->causality != Causality::parameter)
        throw HostError(self + ": component '" + component + "' (kind " + instance->kind + ") has no parameter '" + key + "'");
    }
}

CaseRecord runCase(const Sweep& sweep, const SweepBase& base, const SweepCase& c, const PluginRegistry& plugins) {
  CaseRecord r;
  r.id = c.id;
  r.hash = caseHash(sweep, base, c);
  r.values = c.values;
  const auto started = std::chrono::steady_clock::now();
  try {
    Diagram diagram = Diagram::build(caseScenario(sweep, base, c), plugins);
    RunOptions options;
    options.threads = 1;  // the cases run side by side, one core each
    runDiagram(diagram, r.series, options);
    for (const auto& m : sweep.metrics) {
      std::vector<std::vector<double>> elements;
      for (std::size_t k : targetColumns(diagram, m)) elements.push_back(r.series.values()[k]);
      r.metrics.push_back(metricValue(m.kind, r.series.time(), elements));
    }
    r.status = CaseStatus::ok;
  } catch (const std::exception& e) {
    r.status = CaseStatus::failed;
    r.message = e.what();
    r.metrics.assign(sweep.metrics.size(), std::numeric_limits<double>::quiet_NaN());
  }
  if (r.status != CaseStatus::ok || sweep.keep != Keep::all) r.series = SeriesSink();
  r.wallTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return r;
}

}  // namespace mechsim::host
