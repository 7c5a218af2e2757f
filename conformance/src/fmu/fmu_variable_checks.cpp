// fmu.xml, fmu.variables and fmu.value_references: modelDescription.xml's elements and variables
// against FMI 3.0 §2.4 and FMI 2.0 §2.2.
#include <cctype>
#include <map>
#include <set>

#include "fmu_xml.hpp"
#include "mechsim/conformance/fmu_checks.hpp"
#include "text.hpp"

namespace mechsim::conformance {

namespace {

const std::set<std::string> kTypes3 = {"Float32", "Float64", "Int8",   "UInt8",   "Int16",  "UInt16",
                                       "Int32",   "UInt32",  "Int64",  "UInt64",  "Boolean", "String",
                                       "Binary",  "Enumeration", "Clock"};
const std::set<std::string> kTypes2 = {"Real", "Integer", "Boolean", "String", "Enumeration"};

bool isCIdentifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

// The allowed variabilities of each causality (FMI 3.0 §2.4.7.4 table, FMI 2.0 §2.2.7 table: the same
// apart from structuralParameter, which is 3.0 only).
const std::map<std::string, std::set<std::string>>& variabilities(int version) {
  static const std::map<std::string, std::set<std::string>> fmi3 = {
      {"parameter", {"fixed", "tunable"}},
      {"calculatedParameter", {"fixed", "tunable"}},
      {"structuralParameter", {"fixed", "tunable"}},
      {"input", {"discrete", "continuous"}},
      {"output", {"constant", "discrete", "continuous"}},
      {"local", {"constant", "fixed", "tunable", "discrete", "continuous"}},
      {"independent", {"continuous"}}};
  static const std::map<std::string, std::set<std::string>> fmi2 = [] {
    auto m = fmi3;
    m.erase("structuralParameter");
    return m;
  }();
  return version == 3 ? fmi3 : fmi2;
}

// The allowed values of `initial` for a causality and variability, the first being the default ("" =
// the attribute is not allowed), from the same tables.
std::vector<std::string> initials(int version, const std::string& causality, const std::string& variability) {
  if (causality == "independent") return {""};
  if (causality == "input") return version == 3 ? std::vector<std::string>{"exact"} : std::vector<std::string>{""};
  if (variability == "constant") return {"exact"};
  if (causality == "parameter" || causality == "structuralParameter") return {"exact"};
  if (causality == "calculatedParameter") return {"calculated", "approx"};
  if (causality == "local" && (variability == "fixed" || variability == "tunable")) return {"calculated", "approx"};
  return {"calculated", "exact", "approx"};  // output or local, discrete or continuous
}

Finding unreadable(const std::string& why) { return failed(why); }

}  // namespace

Finding checkFmuXml(const std::string& fmu) {
  FmuXml xml;
  if (auto e = readFmuXml(fmu, xml); !e.empty()) return unreadable(e);
  const XMLElement* root = xml.root;
  std::vector<std::string> problems;
  if (xml.fmiVersion == 0)
    return failed(where(root) + ": fmiVersion '" + std::string(root->Attribute("fmiVersion") ? root->Attribute("fmiVersion") : "") +
                  "' is neither 3.x nor 2.0");
  const char* token = xml.fmiVersion == 3 ? "instantiationToken" : "guid";
  for (const char* required : {"modelName", token})
    if (root->Attribute(required) == nullptr || *root->Attribute(required) == '\0')
      problems.push_back(where(root) + ": the required attribute '" + required + "' is missing or empty");
  const XMLElement* cs = root->FirstChildElement("CoSimulation");
  if (cs == nullptr) problems.push_back(where(root) + ": no <CoSimulation> element (the kit checks Co-Simulation FMUs)");
  else if (!isCIdentifier(cs->Attribute("modelIdentifier") ? cs->Attribute("modelIdentifier") : ""))
    problems.push_back(where(cs) + ": modelIdentifier '" +
                       std::string(cs->Attribute("modelIdentifier") ? cs->Attribute("modelIdentifier") : "") +
                       "' is not a C identifier (it names the binary and, with static linking, its functions)");
  if (root->FirstChildElement("ModelVariables") == nullptr) problems.push_back(where(root) + ": no <ModelVariables>");
  if (root->FirstChildElement("ModelStructure") == nullptr) problems.push_back(where(root) + ": no <ModelStructure>");
  for (const auto& v : xml.variables) {
    if (xml.fmiVersion == 2 && std::string(v.element->Name()) != "ScalarVariable")
      problems.push_back(where(v.element) + ": FMI 2.0 variables are <ScalarVariable> elements");
    else if (v.typed == nullptr || (xml.fmiVersion == 3 ? kTypes3 : kTypes2).count(v.type) == 0)
      problems.push_back(where(v.element) + ": unknown variable type '" + v.type + "'");
    if (v.name.empty()) problems.push_back(where(v.element) + ": no name");
    if (!v.valueReference)
      problems.push_back(where(v.element) + ": valueReference is missing or not an unsigned 32-bit integer");
  }
  if (!problems.empty()) return failed(joinProblems(problems));
  return passed("FMI " + std::string(root->Attribute("fmiVersion")) + ", model '" + root->Attribute("modelName") + "', " +
                std::to_string(xml.variables.size()) + " variables");
}

Finding checkFmuVariables(const std::string& fmu) {
  FmuXml xml;
  if (auto e = readFmuXml(fmu, xml); !e.empty()) return unreadable(e);
  std::vector<std::string> problems;
  std::set<std::string> names;
  int independents = 0;
  for (const auto& v : xml.variables) {
    const std::string at = where(v.element);
    if (!names.insert(v.name).second) problems.push_back(at + ": the name '" + v.name + "' is used twice");
    const std::string causality = v.causality.empty() ? "local" : v.causality;
    // The default variability: continuous for floating-point variables, discrete for others (FMI 3.0;
    // FMI 2.0 says continuous, which only Real may be: discrete is what it can mean for the others).
    const std::string variability = !v.variability.empty() ? v.variability
                                    : isFloatType(xml.fmiVersion, v.type) ? "continuous"
                                                                          : "discrete";
    const auto& allowed = variabilities(xml.fmiVersion);
    const auto it = allowed.find(causality);
    if (it == allowed.end()) {
      problems.push_back(at + ": causality '" + causality + "' is not an FMI " + (xml.fmiVersion == 3 ? "3.0" : "2.0") +
                         " causality");
      continue;
    }
    if (!std::set<std::string>{"constant", "fixed", "tunable", "discrete", "continuous"}.count(variability)) {
      problems.push_back(at + ": variability '" + variability + "' is not an FMI variability");
      continue;
    }
    if (it->second.count(variability) == 0)
      problems.push_back(at + ": causality '" + causality + "' with variability '" + variability +
                         "' is not a combination the standard allows");
    if (variability == "continuous" && !isFloatType(xml.fmiVersion, v.type))
      problems.push_back(at + ": a " + v.type + " variable cannot be continuous (only floating-point variables can)");
    if (causality == "independent") {
      ++independents;
      if (!isFloatType(xml.fmiVersion, v.type))
        problems.push_back(at + ": the independent variable must be floating-point, not " + v.type);
      if (v.hasStart) problems.push_back(at + ": the independent variable cannot have a start value");
    }
    const auto choices = initials(xml.fmiVersion, causality, variability);
    bool allowedInitial = false;
    for (const auto& c : choices) allowedInitial = allowedInitial || c == v.initial;
    if (!v.initial.empty() && !allowedInitial)
      problems.push_back(at + ": initial '" + v.initial + "' is not allowed for causality '" + causality +
                         "' and variability '" + variability + "'" +
                         (choices.front().empty() ? " (no initial at all)" : ""));
    const std::string initial = v.initial.empty() ? choices.front() : v.initial;
    if ((initial == "exact" || initial == "approx" || (causality == "input" && xml.fmiVersion == 2)) && !v.hasStart &&
        v.type != "Clock")
      problems.push_back(at + ": a start value is required (causality '" + causality + "', initial '" +
                         (initial.empty() ? "none" : initial) + "')");
    if (initial == "calculated" && v.hasStart)
      problems.push_back(at + ": initial 'calculated' does not allow a start value");
  }
  if (independents > 1) problems.push_back("modelDescription.xml: " + std::to_string(independents) + " independent variables; at most one is allowed");
  if (!problems.empty()) return failed(joinProblems(problems));
  return passed(std::to_string(xml.variables.size()) + " variables: causality, variability, initial and start as the standard allows");
}

Finding checkFmuValueReferences(const std::string& fmu) {
  FmuXml xml;
  if (auto e = readFmuXml(fmu, xml); !e.empty()) return unreadable(e);
  std::vector<std::string> problems;
  // FMI 3.0: one value reference per variable (aliases are <Alias> elements, not shared references).
  // FMI 2.0: per base type; variables of one type sharing one are aliases, and at most one of an
  // alias set that is not constant has a start value.
  std::map<std::pair<std::string, std::uint32_t>, std::vector<const XmlVariable*>> byRef;
  for (const auto& v : xml.variables)
    if (v.valueReference) byRef[{xml.fmiVersion == 3 ? std::string() : v.type, *v.valueReference}].push_back(&v);
  for (const auto& [key, vars] : byRef) {
    if (vars.size() < 2) continue;
    std::string list;
    int starts = 0;
    for (const auto* v : vars) {
      list += (list.empty() ? "'" : ", '") + v->name + "' (" + v->type + ", line " + std::to_string(v->element->GetLineNum()) + ")";
      starts += v->hasStart && v->variability != "constant";
    }
    if (xml.fmiVersion == 3)
      problems.push_back("valueReference " + std::to_string(key.second) + " is used by " + list +
                         "; FMI 3.0 requires a unique value reference for every variable");
    else if (starts > 1)
      problems.push_back(key.first + " valueReference " + std::to_string(key.second) + " is shared by the aliases " + list +
                         ", of which " + std::to_string(starts) + " have a start value (at most one may)");
  }
  if (!problems.empty()) return failed(joinProblems(problems));
  return passed(std::to_string(byRef.size()) + std::string(xml.fmiVersion == 3 ? " unique value references" : " value references per type, aliases consistent"));
}

}  // namespace mechsim::conformance
