#include "mechsim/fmi/model_description.hpp"

#include <tinyxml2.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <stdexcept>

#include "mechsim/fmi/defaults.hpp"
#include "mechsim/fmi/instantiation_token.hpp"
#include "mechsim/fmi/si_units.hpp"

namespace mechsim::fmi {

namespace {

using tinyxml2::XMLElement;

// Shortest decimal that reads back as the same double.
std::string number(double x) {
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, x);
    if (std::strtod(text, nullptr) == x) break;
  }
  return text;
}

// FMI 2.0 Integer and Enumeration values are 32-bit ints (FMI 2.0 §3.2.2): a start or item value
// beyond that is an export error, not a value someone else's importer would cut.
void requireInt32(const VariableInfo& v, std::int64_t n, const char* what) {
  if (n >= std::numeric_limits<std::int32_t>::min() && n <= std::numeric_limits<std::int32_t>::max()) return;
  throw std::invalid_argument(std::string(toString(v.type)) + " '" + v.name + "': " + what + " " + std::to_string(n) +
                              " is beyond the 32 bits of an FMI 2.0 Integer (FMI 3.0 has Int64)");
}

bool isInitialUnknown(const VariableInfo& v) { return v.causality == Causality::output && v.initial == Initial::calculated; }

// Writes one variable's common attributes; `start` is omitted where FMI forbids it (initial calculated).
void describe(XMLElement* e, const VariableInfo& v) {
  e->SetAttribute("name", v.name.c_str());
  e->SetAttribute("valueReference", v.valueRef);
  if (!v.description.empty()) e->SetAttribute("description", v.description.c_str());
  e->SetAttribute("causality", toString(v.causality));
  // Only Float variables may be continuous (FMI 3.0 §2.4.7.4, FMI 2.0 §2.2.7): the others are discrete.
  const bool discrete = v.type != VariableType::float64 && v.variability == Variability::continuous;
  e->SetAttribute("variability", discrete ? "discrete" : toString(v.variability));
  // Inputs take no `initial` (their start is always used); the others say how start is read.
  if (v.causality != Causality::input) e->SetAttribute("initial", toString(v.initial));
}

class Writer {
 public:
  explicit Writer(const ModelDescriptionInput& in) : in_(in), info_(*in.info), fmi3_(in.fmiVersion == 3) {}

  std::string write() {
    doc_.InsertEndChild(doc_.NewDeclaration("xml version=\"1.0\" encoding=\"UTF-8\""));
    XMLElement* root = doc_.NewElement("fmiModelDescription");
    doc_.InsertEndChild(root);
    root->SetAttribute("fmiVersion", fmi3_ ? "3.0" : "2.0");
    root->SetAttribute("modelName", info_.kind.c_str());
    root->SetAttribute(fmi3_ ? "instantiationToken" : "guid", in_.instantiationToken.c_str());
    root->SetAttribute("description", info_.description.c_str());
    root->SetAttribute("version", in_.pluginVersion.c_str());
    root->SetAttribute("generationTool", ("mechsim " MECHSIM_VERSION " (plugin " + in_.pluginName + " " +
                                          in_.pluginVersion + ")").c_str());
    root->SetAttribute("generationDateAndTime", in_.generationDateAndTime.c_str());
    root->SetAttribute("variableNamingConvention", "flat");

    XMLElement* cs = child(root, "CoSimulation");
    cs->SetAttribute("modelIdentifier", in_.modelIdentifier.c_str());
    cs->SetAttribute("canHandleVariableCommunicationStepSize", info_.canHandleVariableStepSize);
    cs->SetAttribute(fmi3_ ? "canGetAndSetFMUState" : "canGetAndSetFMUstate", info_.canGetAndSetState);
    cs->SetAttribute(fmi3_ ? "canSerializeFMUState" : "canSerializeFMUstate", info_.canGetAndSetState);
    cs->SetAttribute("canBeInstantiatedOnlyOncePerProcess", false);
    if (fmi3_) {
      cs->SetAttribute("hasEventMode", false);
      cs->SetAttribute("providesIntermediateUpdate", false);
      cs->SetAttribute("mightReturnEarlyFromDoStep", false);
      cs->SetAttribute("canReturnEarlyAfterIntermediateUpdate", false);
      cs->SetAttribute("providesDirectionalDerivatives", false);
      cs->SetAttribute("providesAdjointDerivatives", false);
      cs->SetAttribute("providesPerElementDependencies", false);
    } else {
      cs->SetAttribute("canInterpolateInputs", false);
      cs->SetAttribute("maxOutputDerivativeOrder", 0);
      cs->SetAttribute("canRunAsynchronuously", false);  // the standard's spelling
      cs->SetAttribute("providesDirectionalDerivative", false);
      cs->SetAttribute("canNotUseMemoryManagementFunctions", true);
    }

    unitDefinitions(root);
    typeDefinitions(root);
    XMLElement* categories = child(root, "LogCategories");
    for (const char* c : kLogCategories) child(categories, "Category")->SetAttribute("name", c);
    XMLElement* experiment = child(root, "DefaultExperiment");
    experiment->SetAttribute("startTime", number(kDefaultStartTime).c_str());
    experiment->SetAttribute("tolerance", number(kDefaultTolerance).c_str());
    experiment->SetAttribute("stepSize", number(kDefaultStepSize).c_str());
    modelVariables(root);
    modelStructure(root);

    tinyxml2::XMLPrinter printer;
    doc_.Print(&printer);
    return printer.CStr();
  }

 private:
  XMLElement* child(XMLElement* parent, const char* name) {
    XMLElement* e = doc_.NewElement(name);
    parent->InsertEndChild(e);
    return e;
  }

  void unitDefinitions(XMLElement* root) {
    std::map<std::string, BaseUnit> units;
    for (const auto& v : info_.variables) {
      if (v.type != VariableType::float64) continue;  // FMI gives units to Float variables only
      try {
        units.emplace(v.unit, baseUnitOf(v.unit));
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("variable '" + v.name + "': " + e.what());
      }
    }
    units.emplace("s", baseUnitOf("s"));  // time
    XMLElement* definitions = child(root, "UnitDefinitions");
    for (const auto& [name, base] : units) {
      XMLElement* unit = child(definitions, "Unit");
      unit->SetAttribute("name", name.c_str());
      XMLElement* b = child(unit, "BaseUnit");
      for (std::size_t i = 0; i < base.exponents.size(); ++i)
        if (base.exponents[i] != 0) b->SetAttribute(kBaseUnitNames[i], base.exponents[i]);
    }
  }

  // One enumeration type per Enumeration variable, named after it (type and variable names are
  // separate name spaces).
  void typeDefinitions(XMLElement* root) {
    XMLElement* definitions = nullptr;
    for (const auto& v : info_.variables) {
      if (v.type != VariableType::enumeration) continue;
      if (definitions == nullptr) definitions = child(root, "TypeDefinitions");
      XMLElement* type = child(definitions, fmi3_ ? "EnumerationType" : "SimpleType");
      type->SetAttribute("name", v.name.c_str());
      XMLElement* items = fmi3_ ? type : child(type, "Enumeration");
      for (const auto& item : v.items) {
        if (!fmi3_) requireInt32(v, item.value, ("item '" + item.name + "' =").c_str());
        XMLElement* e = child(items, "Item");
        e->SetAttribute("name", item.name.c_str());
        e->SetAttribute("value", std::to_string(item.value).c_str());
        if (!item.description.empty()) e->SetAttribute("description", item.description.c_str());
      }
    }
  }

  // The element of a variable's type: FMI 3.0 Float64/Int64/Boolean/String/Enumeration, FMI 2.0
  // Real/Integer/Boolean/String/Enumeration (an FMI 2.0 Integer has 32 bits: start and item values
  // beyond are refused here, values read beyond by fmi2GetInteger).
  const char* typeElement(VariableType t) const {
    switch (t) {
      case VariableType::float64: return fmi3_ ? "Float64" : "Real";
      case VariableType::int64: return fmi3_ ? "Int64" : "Integer";
      case VariableType::boolean: return "Boolean";
      case VariableType::string: return "String";
      case VariableType::enumeration: return "Enumeration";
    }
    return "?";
  }

  void modelVariables(XMLElement* root) {
    XMLElement* list = child(root, "ModelVariables");
    for (const auto& v : info_.variables) {
      const bool hasStart = v.causality == Causality::input || v.initial == Initial::exact;
      const Value value = startValue(v, in_.parameters);
      XMLElement* e = fmi3_ ? child(list, typeElement(v.type)) : child(list, "ScalarVariable");
      describe(e, v);
      XMLElement* typed = fmi3_ ? e : child(e, typeElement(v.type));
      if (v.type == VariableType::float64) typed->SetAttribute("unit", v.unit.c_str());
      if (v.type == VariableType::enumeration) typed->SetAttribute("declaredType", v.name.c_str());
      if (hasStart) {
        if (const double* x = std::get_if<double>(&value)) {
          typed->SetAttribute("start", number(*x).c_str());
        } else if (const std::int64_t* n = std::get_if<std::int64_t>(&value)) {
          if (!fmi3_) requireInt32(v, *n, "start value");
          typed->SetAttribute("start", std::to_string(*n).c_str());
        } else if (const bool* b = std::get_if<bool>(&value)) {
          typed->SetAttribute("start", *b ? "true" : "false");
        } else if (fmi3_) {
          child(typed, "Start")->SetAttribute("value", std::get<std::string>(value).c_str());
        } else {
          typed->SetAttribute("start", std::get<std::string>(value).c_str());
        }
      }
      index_[v.valueRef] = ++count_;
    }
    const ValueRef time = timeValueReference(info_);
    XMLElement* t = child(list, fmi3_ ? "Float64" : "ScalarVariable");
    t->SetAttribute("name", "time");
    t->SetAttribute("valueReference", time);
    t->SetAttribute("description", "simulation time");
    t->SetAttribute("causality", "independent");
    t->SetAttribute("variability", "continuous");
    (fmi3_ ? t : child(t, "Real"))->SetAttribute("unit", "s");
    index_[time] = ++count_;
  }

  // FMI 3.0 refers to variables by value reference, FMI 2.0 by their 1-based index in ModelVariables.
  std::string reference(ValueRef r) const { return std::to_string(fmi3_ ? r : index_.at(r)); }

  void modelStructure(XMLElement* root) {
    XMLElement* structure = child(root, "ModelStructure");
    XMLElement* outputs = fmi3_ ? structure : child(structure, "Outputs");
    for (const auto& v : info_.variables) {
      if (v.causality != Causality::output) continue;
      XMLElement* e = child(outputs, fmi3_ ? "Output" : "Unknown");
      e->SetAttribute(fmi3_ ? "valueReference" : "index", reference(v.valueRef).c_str());
      std::string dependencies;
      for (ValueRef d : v.dependsOn) dependencies += (dependencies.empty() ? "" : " ") + reference(d);
      e->SetAttribute("dependencies", dependencies.c_str());  // empty: no direct feedthrough
    }
    // Initial unknowns without `dependencies`: they may depend on every parameter and input.
    XMLElement* initial = nullptr;
    for (const auto& v : info_.variables) {
      if (!isInitialUnknown(v)) continue;
      if (!fmi3_ && initial == nullptr) initial = child(structure, "InitialUnknowns");
      XMLElement* e = child(fmi3_ ? structure : initial, fmi3_ ? "InitialUnknown" : "Unknown");
      e->SetAttribute(fmi3_ ? "valueReference" : "index", reference(v.valueRef).c_str());
    }
  }

  const ModelDescriptionInput& in_;
  const ComponentInfo& info_;
  const bool fmi3_;
  tinyxml2::XMLDocument doc_;
  std::map<ValueRef, std::size_t> index_;
  std::size_t count_ = 0;
};

}  // namespace

ValueRef timeValueReference(const ComponentInfo& info) { return static_cast<ValueRef>(info.variables.size()); }

std::string modelDescription(const ModelDescriptionInput& input) { return Writer(input).write(); }

}  // namespace mechsim::fmi
