// fmu.model_structure: <ModelStructure> (FMI 3.0 §2.4.8, FMI 2.0 §2.2.8). Every output is listed
// once as an output and nothing else is; every entry and every dependency refers to an existing
// variable (FMI 3.0 by valueReference, FMI 2.0 by 1-based index into ModelVariables), not to itself;
// dependenciesKind has one known kind per dependency; every output with initial approx or
// calculated, and every calculated parameter, is an initial unknown.
#include <map>
#include <set>

#include "fmu_xml.hpp"
#include "mechsim/conformance/fmu_checks.hpp"
#include "text.hpp"

namespace mechsim::conformance {

namespace {

class Structure {
 public:
  explicit Structure(const FmuXml& xml) : xml_(xml) {
    for (const auto& v : xml.variables)
      if (v.valueReference) byRef_[*v.valueReference] = &v;
  }

  // The variable an entry's reference `text` names (nullptr, with a problem, if none).
  const XmlVariable* variable(const XMLElement* e, const char* attribute, const std::string& text) {
    const auto n = unsigned32(text.c_str());
    const XmlVariable* v = nullptr;
    if (n && xml_.fmiVersion == 3 && byRef_.count(*n)) v = byRef_.at(*n);
    if (n && xml_.fmiVersion == 2 && *n >= 1 && *n <= xml_.variables.size()) v = &xml_.variables[*n - 1];
    if (v == nullptr)
      problems.push_back(where(e) + ": " + attribute + " '" + text + "' names no variable (" +
                         (xml_.fmiVersion == 3 ? "no such valueReference" : "no such index in ModelVariables") + ")");
    return v;
  }

  // An entry (Output, InitialUnknown, ...): the variable it lists, with its dependencies checked.
  const XmlVariable* entry(const XMLElement* e) {
    const char* attribute = xml_.fmiVersion == 3 ? "valueReference" : "index";
    const char* ref = e->Attribute(attribute);
    if (ref == nullptr) {
      problems.push_back(where(e) + ": attribute '" + std::string(attribute) + "' is missing");
      return nullptr;
    }
    const XmlVariable* self = variable(e, attribute, ref);
    const auto deps = items(e->Attribute("dependencies"));
    for (const auto& d : deps)
      if (const XmlVariable* dep = variable(e, "dependencies", d); dep != nullptr && dep == self)
        problems.push_back(where(e) + ": '" + self->name + "' is listed as depending on itself");
    if (const char* kinds = e->Attribute("dependenciesKind")) {
      if (e->Attribute("dependencies") == nullptr) problems.push_back(where(e) + ": dependenciesKind without dependencies");
      const auto k = items(kinds);
      if (k.size() != deps.size())
        problems.push_back(where(e) + ": " + std::to_string(k.size()) + " dependenciesKind for " +
                           std::to_string(deps.size()) + " dependencies");
      static const std::set<std::string> known = {"dependent", "constant", "fixed", "tunable", "discrete", "independent"};
      for (const auto& kind : k)
        if (!known.count(kind) || (kind == "independent" && xml_.fmiVersion == 2))
          problems.push_back(where(e) + ": dependenciesKind '" + kind + "' is not a kind of dependency");
    }
    return self;
  }

  std::vector<std::string> problems;

 private:
  const FmuXml& xml_;
  std::map<std::uint32_t, const XmlVariable*> byRef_;
};

// The FMI 2.0 list element <Outputs>, <Derivatives> or <InitialUnknowns> as {element, its <Unknown>s}.
std::vector<const XMLElement*> unknowns(const XMLElement* list) {
  std::vector<const XMLElement*> out;
  for (const XMLElement* e = list ? list->FirstChildElement("Unknown") : nullptr; e; e = e->NextSiblingElement("Unknown"))
    out.push_back(e);
  return out;
}

}  // namespace

Finding checkFmuModelStructure(const std::string& fmu) {
  FmuXml xml;
  if (auto e = readFmuXml(fmu, xml); !e.empty()) return failed(e);
  const XMLElement* s = xml.root->FirstChildElement("ModelStructure");
  if (s == nullptr) return failed("modelDescription.xml: no <ModelStructure>");
  Structure structure(xml);
  std::vector<const XMLElement*> outputs, initial, others;
  if (xml.fmiVersion == 3) {
    for (const XMLElement* e = s->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string name = e->Name();
      if (name == "Output") outputs.push_back(e);
      else if (name == "InitialUnknown") initial.push_back(e);
      else if (name == "ContinuousStateDerivative" || name == "ClockedState" || name == "EventIndicator") others.push_back(e);
      else structure.problems.push_back(where(e) + ": not an element of <ModelStructure>");
    }
  } else {
    outputs = unknowns(s->FirstChildElement("Outputs"));
    initial = unknowns(s->FirstChildElement("InitialUnknowns"));
    others = unknowns(s->FirstChildElement("Derivatives"));
  }
  std::map<const XmlVariable*, int> listed;
  for (const XMLElement* e : outputs)
    if (const XmlVariable* v = structure.entry(e)) {
      if (v->causality != "output")
        structure.problems.push_back(where(e) + ": lists '" + v->name + "' as an output, but its causality is '" +
                                     (v->causality.empty() ? "local" : v->causality) + "'");
      if (++listed[v] == 2) structure.problems.push_back(where(e) + ": output '" + v->name + "' is listed twice");
    }
  std::set<const XmlVariable*> initialUnknowns;
  for (const XMLElement* e : initial)
    if (const XmlVariable* v = structure.entry(e)) initialUnknowns.insert(v);
  for (const XMLElement* e : others) structure.entry(e);
  for (const auto& v : xml.variables) {
    if (v.causality == "output" && listed.count(&v) == 0)
      structure.problems.push_back(where(v.element) + ": output '" + v.name + "' is not listed in <ModelStructure> " +
                                   (xml.fmiVersion == 3 ? "as an <Output>" : "<Outputs>"));
    const bool computed = v.initial.empty() ? v.causality == "calculatedParameter" || (v.causality == "output" && v.variability != "constant")
                                            : v.initial == "approx" || v.initial == "calculated";
    if ((v.causality == "output" || v.causality == "calculatedParameter") && computed && initialUnknowns.count(&v) == 0)
      structure.problems.push_back(where(v.element) + ": '" + v.name + "' (" + v.causality + ", initial " +
                                   (v.initial.empty() ? "calculated by default" : v.initial) +
                                   ") is not listed as an initial unknown");
  }
  if (!structure.problems.empty()) return failed(joinProblems(structure.problems));
  return passed(std::to_string(outputs.size()) + " outputs and " + std::to_string(initial.size()) +
                " initial unknowns listed, every reference valid");
}

}  // namespace mechsim::conformance
