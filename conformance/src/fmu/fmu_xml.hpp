#pragma once
// An FMU's modelDescription.xml read straight from its archive (libzip) and parsed (tinyxml2), with
// the variables as written (attributes not defaulted), for the checks of the standard's rules.
#include <tinyxml2.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mechsim::conformance {

using tinyxml2::XMLElement;

struct XmlVariable {
  const XMLElement* element = nullptr;  // FMI 3.0 <Float64 ...>; FMI 2.0 <ScalarVariable>
  const XMLElement* typed = nullptr;    // FMI 3.0 the same; FMI 2.0 its <Real>, <Integer>, ...
  std::string type;                     // "Float64", "Int32", "Real", ...
  std::size_t index = 0;                // 1-based position in ModelVariables (FMI 2.0 refers to it)
  std::string name, causality, variability, initial;  // "" where the attribute is absent
  bool hasStart = false;
  std::optional<std::uint32_t> valueReference;  // none if absent or not an unsigned 32-bit integer
};

struct FmuXml {
  std::unique_ptr<tinyxml2::XMLDocument> document;
  const XMLElement* root = nullptr;
  int fmiVersion = 0;  // 3, 2, or 0 for any other fmiVersion
  std::vector<XmlVariable> variables;
};

// Reads and parses modelDescription.xml of `fmu`; "" or why it cannot (the file, the archive, the
// parser's line and message).
std::string readFmuXml(const std::string& fmu, FmuXml& xml);

// Where an element is, for messages: `modelDescription.xml:12: <Float64 name="x">`.
std::string where(const XMLElement* e);

// Whether `type` is a floating-point type (Float32/Float64 in FMI 3.0, Real in 2.0): only those may be continuous.
bool isFloatType(int fmiVersion, const std::string& type);

// The unsigned 32-bit integer `text`, if it is one.
std::optional<std::uint32_t> unsigned32(const char* text);

// Whitespace-separated items of an attribute such as dependencies.
std::vector<std::string> items(const char* list);

}  // namespace mechsim::conformance
