// fmu.units: the units of modelDescription.xml (FMI 3.0 §2.4.3-2.4.4, FMI 2.0 §2.2.2-2.2.3). A unit
// named by a variable or a type definition must be a <Unit> of <UnitDefinitions>, defined once; a
// displayUnit must be one of that unit's <DisplayUnit>s; a declaredType must be a type definition.
#include <map>
#include <set>

#include "fmu_xml.hpp"
#include "mechsim/conformance/fmu_checks.hpp"
#include "text.hpp"

namespace mechsim::conformance {

Finding checkFmuUnits(const std::string& fmu) {
  FmuXml xml;
  if (auto e = readFmuXml(fmu, xml); !e.empty()) return failed(e);
  std::vector<std::string> problems;
  std::map<std::string, std::set<std::string>> units;  // unit -> its display units
  if (const XMLElement* defs = xml.root->FirstChildElement("UnitDefinitions"))
    for (const XMLElement* u = defs->FirstChildElement("Unit"); u; u = u->NextSiblingElement("Unit")) {
      const char* name = u->Attribute("name");
      if (name == nullptr || *name == '\0') {
        problems.push_back(where(u) + ": a unit without a name");
        continue;
      }
      if (units.count(name)) problems.push_back(where(u) + ": unit '" + name + "' is defined twice");
      auto& display = units[name];
      for (const XMLElement* d = u->FirstChildElement("DisplayUnit"); d; d = d->NextSiblingElement("DisplayUnit"))
        if (const char* n = d->Attribute("name")) display.insert(n);
    }

  // Type definitions: FMI 3.0 <Float64Type name unit>, FMI 2.0 <SimpleType name><Real unit/></SimpleType>.
  std::map<std::string, std::string> typeUnits;  // declared type -> its unit ("" if none)
  std::set<std::string> types;
  auto usesUnit = [&](const XMLElement* e, const XMLElement* at) -> std::string {
    const char* unit = e->Attribute("unit");
    if (unit == nullptr) return {};
    if (units.count(unit) == 0)
      problems.push_back(where(at) + ": unit '" + std::string(unit) + "' is not defined in <UnitDefinitions>");
    return unit;
  };
  auto displayUnit = [&](const XMLElement* e, const XMLElement* at, const std::string& unit) {
    const char* display = e->Attribute("displayUnit");
    if (display == nullptr) return;
    if (unit.empty()) problems.push_back(where(at) + ": displayUnit '" + std::string(display) + "' without a unit");
    else if (units.count(unit) && units.at(unit).count(display) == 0)
      problems.push_back(where(at) + ": displayUnit '" + std::string(display) + "' is not a display unit of '" + unit + "'");
  };
  if (const XMLElement* defs = xml.root->FirstChildElement("TypeDefinitions"))
    for (const XMLElement* t = defs->FirstChildElement(); t; t = t->NextSiblingElement()) {
      const char* name = t->Attribute("name");
      if (name == nullptr) continue;
      types.insert(name);
      const XMLElement* typed = xml.fmiVersion == 2 ? t->FirstChildElement() : t;
      if (typed == nullptr) continue;
      const std::string unit = usesUnit(typed, t);
      displayUnit(typed, t, unit);
      typeUnits[name] = unit;
    }

  int used = 0;
  for (const auto& v : xml.variables) {
    if (v.typed == nullptr) continue;
    std::string unit = usesUnit(v.typed, v.element);
    const char* declared = v.typed->Attribute("declaredType");
    if (declared != nullptr && types.count(declared) == 0)
      problems.push_back(where(v.element) + ": declaredType '" + std::string(declared) + "' is not a type definition");
    if (unit.empty() && declared != nullptr && typeUnits.count(declared)) unit = typeUnits.at(declared);
    displayUnit(v.typed, v.element, unit);
    used += !unit.empty();
  }
  if (!problems.empty()) return failed(joinProblems(problems));
  return passed(std::to_string(units.size()) + " units defined; " + std::to_string(used) + " variables with a unit, each defined");
}

}  // namespace mechsim::conformance
