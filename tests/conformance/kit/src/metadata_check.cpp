// component.instantiate and component.metadata.
#include <cmath>
#include <map>
#include <set>

#include "mechsim/conformance/component_checks.hpp"
#include "si_units.hpp"
#include "text.hpp"

namespace mechsim::conformance {

namespace {

// FMI 3.0 (§2.4.7.4) allows parameter × {fixed, tunable}, input × {continuous}, output ×
// {continuous}, local × any; a parameter's start is exact, an input needs its start (exact), and a
// fixed or tunable local is computed from parameters (calculated).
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
    if (std::string why; !isSiUnit(v.unit, why)) problems.push_back("'" + v.name + "': " + why);
    if (!std::isfinite(v.start)) problems.push_back("'" + v.name + "' has a non-finite start value " + str(v.start));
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
