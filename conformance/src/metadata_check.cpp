// component.instantiate and component.metadata.
#include <cmath>
#include <map>
#include <set>

#include "mechsim/conformance/component_checks.hpp"
#include "mechsim/value.hpp"
#include "si_units.hpp"
#include "text.hpp"

namespace mechsim::conformance {

namespace {

// FMI 3.0 (§2.4.7.4) allows parameter × {fixed, tunable}, input × {continuous}, output ×
// {continuous}, local × any; a parameter's start is exact, an input needs its start (exact), and a
// fixed or tunable local is computed from parameters (calculated).
// The start value is of the variable's type (and finite, or an item of an Enumeration); only Float64
// variables have a unit; an Enumeration has items with distinct names and values.
std::string typeProblem(const VariableInfo& v) {
  if (v.start.index() != valueIndex(v.type))
    return std::string("its start value is not of its type ") + toString(v.type);
  if (const double* x = std::get_if<double>(&v.start); x != nullptr && !std::isfinite(*x))
    return "non-finite start value " + str(*x);
  if (v.type != VariableType::float64 && !v.unit.empty())
    return std::string("a ") + toString(v.type) + " variable has no unit in FMI, but declares '" + v.unit + "'";
  if (v.type != VariableType::enumeration) return v.items.empty() ? "" : "only an Enumeration has items";
  if (v.items.empty()) return "an Enumeration without items";
  for (std::size_t i = 0; i < v.items.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (v.items[i].name == v.items[j].name || v.items[i].value == v.items[j].value)
        return "Enumeration items '" + v.items[j].name + "' and '" + v.items[i].name + "' share a name or a value";
  if (findItem(v, std::get<std::int64_t>(v.start)) == nullptr)
    return "start value " + std::to_string(std::get<std::int64_t>(v.start)) + " is none of its items";
  return {};
}

std::string combinationProblem(const VariableInfo& v) {
  const std::string what = "'" + v.name + "' (" + toString(v.causality) + ", " + toString(v.variability) +
                           ", initial " + toString(v.initial) + ")";
  switch (v.causality) {
    case Causality::parameter:
      if (v.variability == Variability::continuous) return what + ": a parameter is fixed or tunable";
      if (v.initial != Initial::exact) return what + ": a parameter's start value is exact";
      break;
    case Causality::input:
      if (v.variability != Variability::continuous) return what + ": a Float64 input is continuous";
      if (v.initial != Initial::exact) return what + ": an input needs an exact start value";
      break;
    case Causality::output:
      if (v.variability != Variability::continuous) return what + ": an output cannot be fixed or tunable";
      break;
    case Causality::local:
      if (v.variability != Variability::continuous && v.initial != Initial::calculated)
        return what + ": a fixed or tunable local is calculated from parameters";
      break;
  }
  return {};
}

}  // namespace

Finding checkInstantiate(const ComponentFactory& make, const std::string& kind) {
  auto c = make();
  if (!c) return failed("the factory returned no instance");
  if (c->info().kind != kind) return failed("info().kind is '" + c->info().kind + "', the descriptor says '" + kind + "'");
  if (c->info().variables.empty()) return failed("the component declares no variables");
  auto second = make();
  if (!second) return failed("the factory returned no second instance");
  return passed(c->info().description.empty() ? "instance created" : c->info().description);
}

Finding checkMetadata(const ComponentFactory& make) {
  auto c = make();
  const ComponentInfo& info = c->info();
  std::vector<std::string> problems;
  std::map<ValueRef, const VariableInfo*> byRef;
  std::set<std::string> names;
  for (const auto& v : info.variables) {
    if (auto [it, fresh] = byRef.emplace(v.valueRef, &v); !fresh)
      problems.push_back("value reference " + std::to_string(v.valueRef) + " is used by both '" + it->second->name +
                         "' and '" + v.name + "'");
    if (v.name.empty())
      problems.push_back("the variable with value reference " + std::to_string(v.valueRef) + " has no name");
    else if (!names.insert(v.name).second)
      problems.push_back("the name '" + v.name + "' is used twice");
    if (auto p = combinationProblem(v); !p.empty()) problems.push_back(p);
    if (std::string why; v.type == VariableType::float64 && !isSiUnit(v.unit, why))
      problems.push_back("'" + v.name + "': " + why);
    if (auto p = typeProblem(v); !p.empty()) problems.push_back("'" + v.name + "': " + p);
    if (!v.dependsOn.empty() && v.causality != Causality::output)
      problems.push_back("'" + v.name + "' is a " + toString(v.causality) + " but declares dependsOn (outputs only)");
  }
  for (const auto& v : info.variables)
    for (ValueRef d : v.dependsOn) {
      auto it = byRef.find(d);
      if (it == byRef.end())
        problems.push_back("'" + v.name + "' depends on value reference " + std::to_string(d) + ", which does not exist");
      else if (it->second->causality != Causality::input)
        problems.push_back("'" + v.name + "' depends on '" + it->second->name + "', which is a " +
                           toString(it->second->causality) + ", not an input");
    }
  std::set<std::string> portNames;
  for (const auto& port : info.ports) {
    if (port.name.empty() || !portNames.insert(port.name).second)
      problems.push_back("port name '" + port.name + "' is empty or used twice");
    if (port.elements.empty()) problems.push_back("port '" + port.name + "' has no elements");
    for (ValueRef e : port.elements) {
      auto it = byRef.find(e);
      if (it == byRef.end())
        problems.push_back("port '" + port.name + "' names value reference " + std::to_string(e) + ", which does not exist");
      else if (it->second->causality != port.causality)
        problems.push_back("port '" + port.name + "' is an " + toString(port.causality) + " port but its element '" +
                           it->second->name + "' is a " + toString(it->second->causality));
    }
  }
  if (!problems.empty()) return failed(joinProblems(problems));
  return passed(std::to_string(info.variables.size()) + " variables, " + std::to_string(info.ports.size()) + " ports");
}

}  // namespace mechsim::conformance
