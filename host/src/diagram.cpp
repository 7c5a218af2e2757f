#include "mechsim/host/diagram.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "isolated_component.hpp"
#include "mechsim/host/error.hpp"
#include "mechsim/host/variable_lookup.hpp"
#include "mechsim/value.hpp"

namespace mechsim::host {

namespace {

constexpr double kPi = 3.14159265358979323846;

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
  Builder(const Scenario& s, const PluginRegistry& plugins, const fmi::FmuLog& log, const IsolationOptions& isolation)
      : scenario_(s), plugins_(plugins), log_(log), isolation_(isolation) {}

  void instantiate(std::vector<Instance>& instances) {
    for (const auto& spec : scenario_.components) {
      const bool isolated = isolation_.everyComponent || spec.isolation == Isolation::process;
      if (spec.kind == kFmuKind) {
        instances.push_back({spec.name, "fmu '" + spec.file.string() + "'", spec.where,
                             isolated ? isolate(spec, {WorkerTarget::Source::fmu, fmuFile(scenario_, spec), spec.name})
                                      : importFmu(spec)});
      } else {
        std::shared_ptr<Component> component;
        try {
          component = isolated ? isolate(spec, {WorkerTarget::Source::plugin, plugins_.pluginFor(spec.kind).file(), spec.kind})
                               : plugins_.createComponent(spec.kind);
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
        checkTypes(instances, from, to, k, c.where + ": " + context);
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
      recorded.push_back({instance, ref, instances[instance].name + "." + v->name + " [" + (v->unit.empty() ? "1" : v->unit) + "]", v});
    };
    if (scenario_.records.empty()) {  // every output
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
  // Both ends of a scalar link have the same type; Enumerations also the same items.
  static void checkTypes(const std::vector<Instance>& instances, const Endpoint& from, const Endpoint& to,
                         std::size_t k, const std::string& context) {
    const VariableInfo& out = *findVariable(instances[from.instance].component->info(), from.refs[k]);
    const VariableInfo& in = *findVariable(instances[to.instance].component->info(), to.refs[k]);
    auto text = [](const VariableInfo& v) {
      return std::string(toString(v.type)) + (v.type == VariableType::enumeration ? " (" + itemNames(v) + ")" : "");
    };
    const bool sameItems = std::equal(out.items.begin(), out.items.end(), in.items.begin(), in.items.end(),
                                      [](const EnumerationItem& a, const EnumerationItem& b) {
                                        return a.name == b.name && a.value == b.value;
                                      });
    if (out.type != in.type || !sameItems)
      throw HostError(context + ": type mismatch: output '" + instances[from.instance].name + "." + out.name + "' is " +
                      text(out) + ", input '" + instances[to.instance].name + "." + in.name + "' is " + text(in));
  }
  static std::string article(const Endpoint& e) {
    const std::string c = toString(e.causality);
    return std::string(c == "input" || c == "output" ? "an " : "a ") + c + (e.port ? " port" : "");
  }

  // A named set is an item of the component's `parameter_set` Enumeration (host/README.md).
  void selectParameterSet(const Instance& in, const ComponentSpec& spec) const {
    const std::string self = spec.parameterSetWhere + ": component '" + spec.name + "' (kind " + in.kind + ")";
    const VariableInfo* v = findVariable(in.component->info(), "parameter_set");
    if (v == nullptr || v->causality != Causality::parameter || v->type != VariableType::enumeration)
      throw HostError(self + ": this kind has no 'parameter_set' parameter, so it takes no named parameter set");
    const EnumerationItem* item = findItem(*v, *spec.parameterSet);
    if (item == nullptr)
      throw HostError(self + ": unknown parameter set '" + *spec.parameterSet + "' (sets: " + itemNames(*v) + ")");
    if (!succeeded(in.component->setInt64(&v->valueRef, 1, &item->value)))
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
    if (p.fromDegrees && (v->type != VariableType::float64 || v->unit.rfind("rad", 0) != 0))
      throw HostError(self + ": '" + p.name + "_deg' converts degrees to radians, but '" + p.name + "' has " +
                      (v->type == VariableType::float64 ? "unit '" + v->unit + "'" : std::string("type ") + toString(v->type)));
    Value value;
    std::string why;
    if (!parseValue(*v, p.text, value, why)) throw HostError(self + ": " + why);
    if (p.fromDegrees) value = std::get<double>(value) * kPi / 180.0;
    if (!succeeded(setValue(*in.component, *v, value)))
      throw HostError(self + ": " + p.name + " = " + valueText(*v, value) + " refused: " + in.component->lastMessage());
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

  // The component in a worker process; of an FMU, the host reads the variables it ignores itself.
  std::shared_ptr<Component> isolate(const ComponentSpec& spec, const WorkerTarget& target) {
    try {
      if (target.source == WorkerTarget::Source::fmu) ignored_[spec.name] = fmi::inspectFmu(target.file).description.ignored;
      return IsolatedComponent::start(target, isolation_.callTimeout, log_);
    } catch (const std::exception& e) {
      throw HostError(spec.where + ": component '" + spec.name + "' (isolated): " + e.what());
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
  const IsolationOptions& isolation_;
  std::map<std::string, std::size_t> index_;
  std::map<std::string, std::vector<fmi::IgnoredVariable>> ignored_;  // per FMU instance
};

}  // namespace

Diagram Diagram::build(const Scenario& scenario, const PluginRegistry& plugins, const fmi::FmuLog& fmuLog,
                       const IsolationOptions& isolation) {
  if (!(isolation.callTimeout >= 0.0 && std::isfinite(isolation.callTimeout)))
    throw HostError("the call time-out of isolated components must be a finite number of seconds >= 0");
  Diagram d;
  d.experiment_ = scenario.experiment;
  Builder b(scenario, plugins, fmuLog, isolation);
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
