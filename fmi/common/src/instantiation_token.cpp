#include "mechsim/fmi/instantiation_token.hpp"

#include <cstdint>
#include <cstdio>
#include <sstream>

#include "mechsim/value.hpp"

namespace mechsim::fmi {

namespace {

// FNV-1a (64 bit); two different offset bases give the two halves of the 128-bit token. It detects
// changes, it does not need to resist forgery.
std::uint64_t fnv1a(const std::string& text, std::uint64_t hash) {
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

}  // namespace

Value startValue(const VariableInfo& v, const std::vector<ParameterValue>& parameters) {
  Value start = v.start;
  for (const auto& p : parameters)
    if (p.valueRef == v.valueRef) start = p.value;  // the last one given wins, as in the manifest
  return start;
}

std::string instantiationToken(int fmiVersion, const ComponentInfo& info, const std::string& pluginName,
                               const std::string& pluginVersion, const std::vector<ParameterValue>& parameters) {
  std::ostringstream text;
  text << "fmi " << fmiVersion << "\nkind " << info.kind << "\nplugin " << pluginName << " " << pluginVersion
       << "\nvariable-step " << info.canHandleVariableStepSize << "\nstate " << info.canGetAndSetState << "\n";
  for (const auto& v : info.variables) {
    const Value value = startValue(v, parameters);
    char start[64] = "";
    if (const double* x = std::get_if<double>(&value)) std::snprintf(start, sizeof start, "%a", *x);
    text << v.valueRef << " " << v.name << " " << toString(v.type) << " " << toString(v.causality) << " "
         << toString(v.variability) << " " << toString(v.initial) << " " << v.unit << " "
         << (std::holds_alternative<double>(value) ? std::string(start) : valueText(v, value)) << " [";
    for (const auto& item : v.items) text << " " << item.name << "=" << item.value;
    text << " ] [";
    for (ValueRef d : v.dependsOn) text << " " << d;
    text << " ] " << v.description << "\n";
  }
  const std::string canonical = text.str();
  const std::uint64_t high = fnv1a(canonical, 0xcbf29ce484222325ull);
  const std::uint64_t low = fnv1a(canonical, 0x84222325cbf29ce4ull);
  char token[40];
  std::snprintf(token, sizeof token, "{%08x-%04x-%04x-%04x-%012llx}", static_cast<unsigned>(high >> 32),
                static_cast<unsigned>((high >> 16) & 0xFFFF), static_cast<unsigned>(high & 0xFFFF),
                static_cast<unsigned>(low >> 48), static_cast<unsigned long long>(low & 0xFFFFFFFFFFFFull));
  return token;
}

}  // namespace mechsim::fmi
