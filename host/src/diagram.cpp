#include "mechsim/host/diagram.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "mechsim/host/error.hpp"
#include "mechsim/host/variable_lookup.hpp"

namespace mechsim::host {

namespace {

// Up to a dozen names, for "has no X (Xs: ...)" messages.
std::string nameList(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string list;
  const std::size_t shown = std::min<std::size_t>(names.size(), 12);
  for (std::size_t i = 0; i < shown; ++i) list += (i ? ", " : "") + names[i];
  if (shown < names.size()) list += ", ... (" + std::to_string(names.size()) + " in all; see `mechsim describe`)";
  return list;
}

std::vector<std::string> variableNames(const ComponentInfo& info, Causality causality) {
  std::vector<std::string> names;
  for (const auto& v : info.variables)
    if (v.causality == causality) names.push_back(v.name);
  return names;
}

// A resolved `component.element`: one variable or the elements of a port.
struct Endpoint {
  std::size_t instance;
  std::vector<ValueRef> refs;
  Causality causality;
  std::string text;  // as written
  bool port;
};

class Builder {
 public:
  Builder(const Scenario& s, const PluginRegistry& plugins, const fmi::FmuLog& log)
      : scenario_(s), plugins_(plugins), log_(log) {}

  void instantiate(std::vector<Instance>& instances) {
    for (const auto& spec : scenario_.components) {
      if (spec.kind == kFmuKind) {
        instances.push_back({spec.name, "fmu '" + spec.file.string() + "'", spec.where, importFmu(spec)});
      } else {
        std::shared_ptr<Component> component;
        try {
          component = plugins_.createComponent(spec.kind);
        } catch (const PluginLoadError& e) {
          throw HostError(spec.where + ": component '" + spec.name + "': " + e.what());
        }
        instances.push_back({spec.name, spec.kind, spec.where, std::move(component)});
      }
      index_[spec.name] = instances.size() - 1;
    }
  }

  void setParameters(const std::vector<Instance>& instances, const std::vector<Link>& links) {
    for (std::size_t i = 0; i < instances.size(); ++i) {
      const ComponentSpec& spec = scenario_.components[i];
      if (spec.parameterSet) selectParameterSet(instances[i], spec);
      for (const auto& p : spec.parameters) setParameter(instances[i], p, links);
    }
  }

  Endpoint resolve(const std::vector<Instance>& instances, const std::string& text, const std::string& where,
                   const std::string& context) const {
    const auto dot = text.find('.');
    const std::string component = text.substr(0, dot);
    auto it = index_.find(component);
    if (it == index_.end()) {
      std::vector<std::string> names;
      for (const auto& in : instances) names.push_back(in.name);
      throw HostError(where + ": " + context + ": no component '" + component + "' (components: " + nameList(names) + ")");
    }
    const Instance& in = instances[it->second];
    const ComponentInfo& info = in.component->info();
    if (dot == std::string::npos) {  // a whole component: its outputs
      return {it->second, refsOf(info, Causality::output), Causality::output, text, true};
    }
    const std::string element = text.substr(dot + 1);
    if (const Port* p = findPort(info, element)) return {it->second, p->elements, p->causality, text, true};
    if (const VariableInfo* v = findVariable(info, element)) return {it->second, {v->valueRef}, v->causality, text, false};
    refuseIgnored(in, element, where + ": " + context);
    std::vector<std::string> ports;
    for (const auto& p : info.ports) ports.push_back(p.name);
    throw HostError(where + ": " + context + ": component '" + in.name + "' (kind " + in.kind +
                    ") has no variable or port '" + element + "' (ports: " + nameList(ports) +
                    "; inputs: " + nameList(variableNames(info, Causality::input)) +
                    "; outputs: " + nameList(variableNames(info, Causality::output)) + ")");
  }

  void connect(const std::vector<Instance>& instances, std::vector<Link>& links) const {
    std::map<std::pair<std::size_t, ValueRef>, std::string> driven;  // input -> where
    for (const auto& c : scenario_.connections) {
      const std::string context = "connection '" + c.text() + "'";
      const Endpoint from = resolve(instances, c.from, c.where, context);
      const Endpoint to = resolve(instances, c.to, c.where, context);
      if (from.causality != Causality::output)
        throw HostError(c.where + ": " + context + ": '" + c.from + "' is " + article(from) +
                        "; a connection must start at an output or output port");
      if (to.causality != Causality::input)
        throw HostError(c.where + ": " + context + ": '" + c.to + "' is " + article(to) +
                        "; a connection must end at an input or input port");
      if (from.refs.size() != to.refs.size())
        throw HostError(c.where + ": " + context + ": width mismatch: '" + c.from + "' has " +
                        std::to_string(from.refs.size()) + " element(s), '" + c.to + "' has " +
                        std::to_string(to.refs.size()));
      for (std::size_t k = 0; k < to.refs.size(); ++k) {
        const auto key = std::make_pair(to.instance, to.refs[k]);
        if (auto it = driven.find(key); it != driven.end())
          throw HostError(c.where + ": " + context + ": input '" + instances[to.instance].name + "." +
                          findVariable(instances[to.instance].component->info(), to.refs[k])->name +
                          "' is already connected at " + it->second);
        driven.emplace(key, c.where);
        links.push_back({from.instance, from.refs[k], to.instance, to.refs[k], c.where});
      }
    }
  }

  void record(const std::vector<Instance>& instances, std::vector<RecordedVariable>& recorded) const {
    auto add = [&](std::size_t instance, ValueRef ref) {
      const VariableInfo* v = findVariable(instances[instance].component->info(), ref);
      recorded.push_back({instance, ref, instances[instance].name + "." + v->name + " [" + (v->unit.empty() ? "1" : v->unit) + "]"});
    };
    if (scenario_.records.empty()) {
      for (std::size_t i = 0; i < instances.size(); ++i)
        for (ValueRef r : refsOf(instances[i].component->info(), Causality::output)) add(i, r);
      return;
    }
    for (const auto& r : scenario_.records) {
      const Endpoint e = resolve(instances, r.target, r.where, "record '" + r.target + "'");
      for (ValueRef ref : e.refs) add(e.instance, ref);
    }
  }

 private:
  static std::vector<ValueRef> refsOf(const ComponentInfo& info, Causality causality) {
    std::vector<ValueRef> refs;
    for (const auto& v : info.variables)
      if (v.causality == causality) refs.push_back(v.valueRef);
    return refs;
  }
  static std::string article(const Endpoint& e) {
    const std::string c = toString(e.causality);
    return std::string(c == "input" || c == "output" ? "an " : "a ") + c + (e.port ? " port" : "");
  }

  // Named sets come from the plugin's mechanism description; the component selects one through its
  // `parameter_set` parameter, an index into MechanismDescription::parameterSets (host/README.md).
  void selectParameterSet(const Instance& in, const ComponentSpec& spec) const {
    const std::string self = spec.parameterSetWhere + ": component '" + spec.name + "' (kind " + in.kind + ")";
    if (spec.kind == kFmuKind)
      throw HostError(self + ": an FMU has no named parameter sets; give its 'parameter_set' parameter a number");
    const VariableInfo* v = findVariable(in.component->info(), "parameter_set");
    if (v == nullptr || v->causality != Causality::parameter)
      throw HostError(self + ": this kind has no 'parameter_set' parameter, so it takes no named parameter set");
    const Plugin* plugin = plugins_.pluginForKind(spec.kind);
    if (!plugin->hasMechanism())
      throw HostError(self + ": plugin '" + plugin->name() + "' has no mechanism, so it names no parameter sets");
    std::vector<std::string> sets;
    try {
      sets = plugin->createMechanism()->description().parameterSets;
    } catch (const PluginLoadError& e) {
      throw HostError(self + ": " + e.what());
    }
    const auto it = std::find(sets.begin(), sets.end(), *spec.parameterSet);
    if (it == sets.end())
      throw HostError(self + ": unknown parameter set '" + *spec.parameterSet + "' (sets of plugin '" +
                      plugin->name() + "': " + nameList(sets) + ")");
    const double index = static_cast<double>(it - sets.begin());
    if (!succeeded(in.component->setReal(&v->valueRef, 1, &index)))
      throw HostError(self + ": parameter set '" + *spec.parameterSet + "' refused: " + in.component->lastMessage());
  }

  void setParameter(const Instance& in, const ParameterSpec& p, const std::vector<Link>& links) const {
    const ComponentInfo& info = in.component->info();
    const std::string self = p.where + ": component '" + in.name + "' (kind " + in.kind + ")";
    const VariableInfo* v = findVariable(info, p.name);
    if (v == nullptr) {
      refuseIgnored(in, p.name, self);
      throw HostError(self + ": no parameter '" + p.name + "' (parameters: " +
                      nameList(variableNames(info, Causality::parameter)) + ")");
    }
    if (v->causality != Causality::parameter && v->causality != Causality::input)
      throw HostError(self + ": '" + p.name + "' is an " + toString(v->causality) +
                      "; only parameters and input start values can be set");
    if (v->causality == Causality::input) {
      const std::size_t instanceIndex = index_.at(in.name);
      for (const auto& l : links)
        if (l.toInstance == instanceIndex && l.toRef == v->valueRef)
          throw HostError(self + ": input '" + p.name + "' is connected at " + l.where + ", so it cannot be given a value");
    }
    if (p.fromDegrees && v->unit.rfind("rad", 0) != 0)
      throw HostError(self + ": '" + p.name + "_deg' converts degrees to radians, but '" + p.name + "' has unit '" +
                      v->unit + "'");
    if (!succeeded(in.component->setReal(&v->valueRef, 1, &p.value))) {
      std::ostringstream os;
      os.precision(17);
      os << self << ": " << p.name << " = " << p.value << " refused: " << in.component->lastMessage();
      throw HostError(os.str());
    }
  }

  // Kind fmu: the file is relative to the scenario file's folder.
  std::shared_ptr<Component> importFmu(const ComponentSpec& spec) {
    const std::filesystem::path file = fmuFile(scenario_, spec);
    try {
      fmi::ImportedFmu fmu = fmi::importFmu(file, spec.name, log_);
      ignored_[spec.name] = std::move(fmu.description.ignored);
      return std::move(fmu.component);
    } catch (const fmi::FmuError& e) {
      throw HostError(spec.where + ": component '" + spec.name + "': " + e.what());
    }
  }

  // A variable of an FMU that exists but has a type the host does not exchange.
  void refuseIgnored(const Instance& in, const std::string& name, const std::string& context) const {
    const auto it = ignored_.find(in.name);
    if (it == ignored_.end()) return;
    for (const auto& v : it->second)
      if (v.name == name)
        throw HostError(context + ": variable '" + name + "' of component '" + in.name + "' (kind " + in.kind +
                        ") is of type " + v.type + ": " + v.reason);
  }

  const Scenario& scenario_;
  const PluginRegistry& plugins_;
  const fmi::FmuLog& log_;
  std::map<std::string, std::size_t> index_;
  std::map<std::string, std::vector<fmi::IgnoredVariable>> ignored_;  // per FMU instance
};

}  // namespace

Diagram Diagram::build(const Scenario& scenario, const PluginRegistry& plugins, const fmi::FmuLog& fmuLog) {
  Diagram d;
  d.experiment_ = scenario.experiment;
  Builder b(scenario, plugins, fmuLog);
  b.instantiate(d.instances_);
  b.connect(d.instances_, d.links_);
  b.setParameters(d.instances_, d.links_);
  b.record(d.instances_, d.recorded_);
  std::vector<std::string> names;
  std::vector<const ComponentInfo*> infos;
  for (const auto& in : d.instances_) {
    names.push_back(in.name);
    infos.push_back(&in.component->info());
  }
  d.plan_ = planExchange(names, infos, d.links_);
  d.islands_ = findIslands(d.instances_.size(), d.links_, d.plan_.step);
  return d;
}

}  // namespace mechsim::host
