#include "mechsim/fmi/import/fmu_description.hpp"

#include <tinyxml2.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <set>

#include "mechsim/fmi/import/fmu_error.hpp"

namespace mechsim::fmi {

namespace {

using tinyxml2::XMLElement;

// FMI 3.0 variable elements the host does not exchange (FMI 3.0 §2.4.7); they are ignored.
const std::set<std::string> kOtherTypes3 = {"Float32", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32",
                                            "UInt64", "Binary", "Clock"};

// The variable types the host exchanges, by element name: FMI 3.0 Float64/Int64/Boolean/String/
// Enumeration, FMI 2.0 Real/Integer (an Int64 within 32 bits)/Boolean/String/Enumeration.
std::optional<VariableType> typeOf(const std::string& element, bool fmi3) {
  if (element == (fmi3 ? "Float64" : "Real")) return VariableType::float64;
  if (element == (fmi3 ? "Int64" : "Integer")) return VariableType::int64;
  if (element == "Boolean") return VariableType::boolean;
  if (element == "String") return VariableType::string;
  if (element == "Enumeration") return VariableType::enumeration;
  return std::nullopt;
}

class Reader {
 public:
  Reader(const std::string& source, int fmiVersion) : source_(source), fmi3_(fmiVersion == 3) {}

  [[noreturn]] void fail(const XMLElement* e, const std::string& what) const {
    throw FmuError(source_ + ":" + std::to_string(e->GetLineNum()) + ": " + element(e) + ": " + what);
  }

  // <Float64 name="x"> or <ModelStructure>, for messages.
  static std::string element(const XMLElement* e) {
    const char* name = e->Attribute("name");
    return std::string("<") + e->Name() + (name ? std::string(" name=\"") + name + "\"" : "") + ">";
  }

  std::string text(const XMLElement* e, const char* attribute, const char* fallback = nullptr) const {
    const char* value = e->Attribute(attribute);
    if (value != nullptr) return value;
    if (fallback != nullptr) return fallback;
    fail(e, std::string("attribute '") + attribute + "' is missing");
  }

  bool flag(const XMLElement* e, const char* attribute) const {
    const char* value = e->Attribute(attribute);
    if (value == nullptr) return false;  // every capability flag defaults to false
    if (std::strcmp(value, "true") == 0) return true;
    if (std::strcmp(value, "false") == 0) return false;
    fail(e, std::string("attribute '") + attribute + "' must be true or false, not '" + value + "'");
  }

  std::uint32_t unsignedNumber(const XMLElement* e, const char* attribute, const std::string& value) const {
    errno = 0;
    char* end = nullptr;
    const unsigned long long n = std::strtoull(value.c_str(), &end, 10);
    if (value.empty() || value[0] == '-' || *end != '\0' || errno != 0 || n > 0xffffffffULL)
      fail(e, std::string("attribute '") + attribute + "': '" + value + "' is not an unsigned 32-bit integer");
    return static_cast<std::uint32_t>(n);
  }

  std::optional<double> real(const XMLElement* e, const char* attribute) const {
    const char* value = e->Attribute(attribute);
    if (value == nullptr) return std::nullopt;
    errno = 0;
    char* end = nullptr;
    const double x = std::strtod(value, &end);
    if (*value == '\0' || *end != '\0' || errno != 0 || !std::isfinite(x))
      fail(e, std::string("attribute '") + attribute + "': '" + value + "' is not a finite number");
    return x;
  }

  bool fmi3() const noexcept { return fmi3_; }

 private:
  std::string source_;
  bool fmi3_;
};

Causality causalityOf(const Reader& r, const XMLElement* e, const std::string& c) {
  if (c == "parameter") return Causality::parameter;
  if (c == "input") return Causality::input;
  if (c == "output") return Causality::output;
  if (c == "local" || c == "calculatedParameter") return Causality::local;  // read-only for the host
  r.fail(e, "causality '" + c + "' is not an FMI " + std::string(r.fmi3() ? "3.0" : "2.0") + " causality");
}

Variability variabilityOf(const Reader& r, const XMLElement* e, const std::string& v) {
  if (v == "constant" || v == "fixed") return Variability::fixed;
  if (v == "tunable") return Variability::tunable;
  if (v == "discrete" || v == "continuous") return Variability::continuous;
  r.fail(e, "variability '" + v + "' is not an FMI variability");
}

// The units of declared types (TypeDefinitions), for variables that give none themselves.
std::map<std::string, std::string> declaredUnits(const XMLElement* root, bool fmi3) {
  std::map<std::string, std::string> units;
  const XMLElement* types = root->FirstChildElement("TypeDefinitions");
  for (const XMLElement* t = types ? types->FirstChildElement() : nullptr; t; t = t->NextSiblingElement()) {
    const XMLElement* real = fmi3 ? t : t->FirstChildElement("Real");  // <Float64Type> / <SimpleType><Real>
    if ((fmi3 && std::strcmp(t->Name(), "Float64Type") != 0) || real == nullptr) continue;
    const char* name = t->Attribute("name");
    const char* unit = real->Attribute("unit");
    if (name && unit) units[name] = unit;
  }
  return units;
}

class DescriptionReader {
 public:
  DescriptionReader(const Reader& r, FmuDescription& d) : r_(r), d_(d) {}

  void variables(const XMLElement* root) {
    const XMLElement* list = root->FirstChildElement("ModelVariables");
    if (list == nullptr) r_.fail(root, "no <ModelVariables> element");
    const auto units = declaredUnits(root, r_.fmi3());
    std::size_t index = 0;  // FMI 2.0 ModelStructure refers to variables by 1-based index
    for (const XMLElement* e = list->FirstChildElement(); e; e = e->NextSiblingElement()) {
      ++index;
      if (!r_.fmi3() && std::strcmp(e->Name(), "ScalarVariable") != 0) r_.fail(e, "expected <ScalarVariable>");
      const XMLElement* typed = r_.fmi3() ? e : e->FirstChildElement();
      if (typed == nullptr) r_.fail(e, "no type element (Real, Integer, ...)");
      const std::string type = typed->Name();
      const std::string name = r_.text(e, "name");
      const ValueRef ref = r_.unsignedNumber(e, "valueReference", r_.text(e, "valueReference"));
      allRefs_.insert(ref);
      variableCount_ = index;
      const std::string causality = r_.text(e, "causality", "local");
      const std::optional<VariableType> known = typeOf(type, r_.fmi3());
      if (!known && (!r_.fmi3() || kOtherTypes3.count(type) == 0))
        r_.fail(typed, "unknown variable type '" + type + "'");
      if (causality == "independent") continue;
      if (!known) {
        ignore(name, type, "the host exchanges only Float64, Int64, Boolean, String and Enumeration variables");
        continue;
      }
      if (r_.fmi3() && typed->FirstChildElement("Dimension") != nullptr) {
        ignore(name, type + " array", "the host exchanges only scalar variables");
        continue;
      }
      if (causality == "structuralParameter") {
        ignore(name, type, "structural parameters need configuration mode, which the host does not use");
        continue;
      }
      VariableInfo v;
      v.valueRef = ref;
      v.name = name;
      v.causality = causalityOf(r_, e, causality);
      v.variability = variabilityOf(r_, e, r_.text(e, "variability", "continuous"));
      v.description = r_.text(e, "description", "");
      v.type = *known;
      if (v.type == VariableType::enumeration) v.items = items(typed);
      const bool start = typed->Attribute("start") != nullptr;
      v.start = startOf(typed, v);
      const std::string initial = r_.text(e, "initial", "");
      if (!initial.empty() && initial != "exact" && initial != "approx" && initial != "calculated")
        r_.fail(e, "initial '" + initial + "' is not exact, approx or calculated");
      // Without `initial`, a variable that has a start value starts from it (FMI's defaults give exact
      // for parameters and approx or calculated otherwise; approx is a start value too).
      v.initial = initial == "calculated" || (initial.empty() && !start && v.causality != Causality::input)
                      ? Initial::calculated
                      : Initial::exact;
      v.unit = v.type == VariableType::float64 ? r_.text(typed, "unit", "") : "";
      if (v.unit.empty() && v.type == VariableType::float64)
        if (const char* declared = typed->Attribute("declaredType"))
          if (auto it = units.find(declared); it != units.end()) v.unit = it->second;
      if (v.unit.empty() && v.type == VariableType::float64) v.unit = "1";
      if (auto [it, fresh] = refs_.emplace(ref, name); !fresh && r_.fmi3())
        r_.fail(e, "valueReference " + std::to_string(ref) + " is also that of '" + it->second + "'");
      byIndex_[index] = d_.info.variables.size();
      d_.info.variables.push_back(std::move(v));
    }
  }

  void structure(const XMLElement* root) {
    std::vector<ValueRef> inputs;
    for (const auto& v : d_.info.variables)
      if (v.causality == Causality::input) inputs.push_back(v.valueRef);
    for (auto& v : d_.info.variables)
      if (v.causality == Causality::output) v.dependsOn = inputs;  // the standard's default
    const XMLElement* s = root->FirstChildElement("ModelStructure");
    if (s == nullptr) return;
    const XMLElement* outputs = r_.fmi3() ? s : s->FirstChildElement("Outputs");
    for (const XMLElement* e = outputs ? outputs->FirstChildElement(r_.fmi3() ? "Output" : "Unknown") : nullptr; e;
         e = e->NextSiblingElement(r_.fmi3() ? "Output" : "Unknown")) {
      VariableInfo* output = unknown(e, r_.fmi3() ? "valueReference" : "index", r_.text(e, r_.fmi3() ? "valueReference" : "index"));
      if (output == nullptr || output->causality != Causality::output) continue;  // ignored, or not an output
      const char* list = e->Attribute("dependencies");
      if (list == nullptr) continue;
      output->dependsOn.clear();
      for (const auto& item : split(list)) {
        const VariableInfo* known = unknown(e, "dependencies", item);
        if (known != nullptr && known->causality == Causality::input) output->dependsOn.push_back(known->valueRef);
      }
    }
  }

 private:
  // The items of an Enumeration variable's declared type (FMI 3.0 <EnumerationType>, FMI 2.0
  // <SimpleType><Enumeration>), with value references resolved against TypeDefinitions once.
  std::vector<EnumerationItem> items(const XMLElement* typed) {
    const char* declared = typed->Attribute("declaredType");
    if (declared == nullptr) r_.fail(typed, "an Enumeration needs a declaredType");
    const XMLElement* types = typed->GetDocument()->RootElement()->FirstChildElement("TypeDefinitions");
    for (const XMLElement* t = types ? types->FirstChildElement() : nullptr; t; t = t->NextSiblingElement()) {
      const char* name = t->Attribute("name");
      if (name == nullptr || std::strcmp(name, declared) != 0) continue;
      const XMLElement* list = r_.fmi3() ? t : t->FirstChildElement("Enumeration");
      if (list == nullptr || (r_.fmi3() && std::strcmp(t->Name(), "EnumerationType") != 0))
        r_.fail(typed, std::string("declaredType '") + declared + "' is no enumeration type");
      std::vector<EnumerationItem> result;
      for (const XMLElement* i = list->FirstChildElement("Item"); i; i = i->NextSiblingElement("Item"))
        result.push_back({r_.text(i, "name"), integer(i, "value", r_.text(i, "value")), r_.text(i, "description", "")});
      if (result.empty()) r_.fail(t, "an enumeration type needs at least one <Item>");
      return result;
    }
    r_.fail(typed, std::string("declaredType '") + declared + "' is not in <TypeDefinitions>");
  }

  // An Int64 (FMI 3.0) or an FMI 2.0 Integer or Enumeration value, which has 32 bits (FMI 2.0 §3.2.2).
  std::int64_t integer(const XMLElement* e, const char* attribute, const std::string& text) const {
    std::int64_t n = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), n);
    if (text.empty() || error != std::errc() || end != text.data() + text.size())
      r_.fail(e, std::string("attribute '") + attribute + "': '" + text + "' is not a whole number");
    if (!r_.fmi3() && (n < std::numeric_limits<std::int32_t>::min() || n > std::numeric_limits<std::int32_t>::max()))
      r_.fail(e, std::string("attribute '") + attribute + "': '" + text + "' is beyond the 32 bits of an FMI 2.0 Integer");
    return n;
  }

  Value startOf(const XMLElement* typed, const VariableInfo& v) const {
    const char* text = typed->Attribute("start");
    if (v.type == VariableType::string) {
      // FMI 3.0 gives a String's start as a <Start value="..."/> child, FMI 2.0 as an attribute.
      const XMLElement* child = typed->FirstChildElement("Start");
      if (child != nullptr) text = child->Attribute("value");
      return std::string(text != nullptr ? text : "");
    }
    if (text == nullptr) {
      if (v.type == VariableType::float64) return 0.0;
      if (v.type == VariableType::boolean) return false;
      return v.type == VariableType::enumeration ? v.items.front().value : std::int64_t{0};
    }
    if (v.type == VariableType::float64) return *r_.real(typed, "start");
    if (v.type == VariableType::boolean) {
      const std::string b = text;
      if (b != "true" && b != "false" && b != "1" && b != "0") r_.fail(typed, "start '" + b + "' is not a Boolean");
      return b == "true" || b == "1";
    }
    return integer(typed, "start", text);
  }

  void ignore(const std::string& name, const std::string& type, const std::string& reason) {
    d_.ignored.push_back({name, type, reason});
  }

  static std::vector<std::string> split(const std::string& list) {
    std::vector<std::string> items;
    std::size_t b = list.find_first_not_of(" \t\r\n");
    while (b != std::string::npos) {
      const std::size_t e = list.find_first_of(" \t\r\n", b);
      items.push_back(list.substr(b, e - b));
      b = list.find_first_not_of(" \t\r\n", e);
    }
    return items;
  }

  // The Float64/Real variable a ModelStructure entry refers to (value reference in 3.0, 1-based index
  // in 2.0); nullptr for a variable the host ignores; fails for one that does not exist.
  VariableInfo* unknown(const XMLElement* e, const char* attribute, const std::string& item) {
    const std::uint32_t n = r_.unsignedNumber(e, attribute, item);
    if (r_.fmi3()) {
      for (auto& v : d_.info.variables)
        if (v.valueRef == n) return &v;
      if (allRefs_.count(n) == 0) r_.fail(e, std::string(attribute) + ": no variable has valueReference " + item);
      return nullptr;
    }
    if (auto it = byIndex_.find(n); it != byIndex_.end()) return &d_.info.variables[it->second];
    if (n == 0 || n > variableCount_) r_.fail(e, std::string(attribute) + ": no variable has index " + item);
    return nullptr;
  }

  const Reader& r_;
  FmuDescription& d_;
  std::map<ValueRef, std::string> refs_;
  std::map<std::size_t, std::size_t> byIndex_;  // 1-based index in ModelVariables -> info.variables
  std::set<std::uint32_t> allRefs_;  // every value reference, of any type
  std::size_t variableCount_ = 0;
};

}  // namespace

const char* platformFolder(int fmiVersion) noexcept { return fmiVersion == 3 ? "x86_64-linux" : "linux64"; }

FmuDescription parseModelDescription(const std::string& xml, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw FmuError(source + ":" + std::to_string(doc.ErrorLineNum()) + ": malformed XML: " + doc.ErrorStr());
  const XMLElement* root = doc.RootElement();
  if (root == nullptr || std::strcmp(root->Name(), "fmiModelDescription") != 0)
    throw FmuError(source + ": the root element is not <fmiModelDescription>");

  FmuDescription d;
  const char* version = root->Attribute("fmiVersion");
  d.fmiVersionText = version ? version : "";
  if (d.fmiVersionText.rfind("3.", 0) == 0) d.fmiVersion = 3;
  else if (d.fmiVersionText == "2.0") d.fmiVersion = 2;
  else
    throw FmuError(source + ":" + std::to_string(root->GetLineNum()) + ": <fmiModelDescription>: fmiVersion '" +
                   d.fmiVersionText + "' is not supported (this host imports FMI 3.0 and FMI 2.0)");
  const Reader r(source, d.fmiVersion);
  d.modelName = r.text(root, "modelName");
  d.description = r.text(root, "description", "");
  d.version = r.text(root, "version", "");
  d.generationTool = r.text(root, "generationTool", "");
  d.generationDateAndTime = r.text(root, "generationDateAndTime", "");
  d.instantiationToken = r.text(root, d.fmiVersion == 3 ? "instantiationToken" : "guid");

  d.hasModelExchange = root->FirstChildElement("ModelExchange") != nullptr;
  d.hasScheduledExecution = root->FirstChildElement("ScheduledExecution") != nullptr;
  const XMLElement* cs = root->FirstChildElement("CoSimulation");
  if (cs == nullptr) {
    std::string only = d.hasModelExchange ? "Model Exchange" : "";
    if (d.hasScheduledExecution) only += std::string(only.empty() ? "" : " and ") + "Scheduled Execution";
    r.fail(root, "no <CoSimulation> element: the FMU offers " + (only.empty() ? "no interface type" : only + " only") +
                     "; this host imports Co-Simulation FMUs");
  }
  d.modelIdentifier = r.text(cs, "modelIdentifier");
  d.canHandleVariableStepSize = r.flag(cs, "canHandleVariableCommunicationStepSize");
  d.canGetAndSetState = r.flag(cs, d.fmiVersion == 3 ? "canGetAndSetFMUState" : "canGetAndSetFMUstate");
  d.canSerializeState = r.flag(cs, d.fmiVersion == 3 ? "canSerializeFMUState" : "canSerializeFMUstate");
  d.hasEventMode = d.fmiVersion == 3 && r.flag(cs, "hasEventMode");
  d.needsExecutionTool = r.flag(cs, "needsExecutionTool");
  if (const XMLElement* e = root->FirstChildElement("DefaultExperiment")) {
    d.startTime = r.real(e, "startTime");
    d.stopTime = r.real(e, "stopTime");
    d.tolerance = r.real(e, "tolerance");
    d.stepSize = r.real(e, "stepSize");
  }

  d.info.kind = d.modelName;
  d.info.description = d.description;
  d.info.canHandleVariableStepSize = d.canHandleVariableStepSize;
  // saveState/restoreState go through serialisation (ComponentState holds values, not a pointer).
  d.info.canGetAndSetState = d.canGetAndSetState && d.canSerializeState;
  DescriptionReader reader(r, d);
  reader.variables(root);
  reader.structure(root);
  return d;
}

}  // namespace mechsim::fmi
