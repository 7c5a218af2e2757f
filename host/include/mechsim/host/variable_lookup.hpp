#pragma once
// Lookups in a ComponentInfo by value reference or name (set-up time only: linear scans).
#include <string>

#include "mechsim/component.hpp"

namespace mechsim::host {

inline const VariableInfo* findVariable(const ComponentInfo& info, ValueRef ref) noexcept {
  for (const auto& v : info.variables)
    if (v.valueRef == ref) return &v;
  return nullptr;
}

inline const VariableInfo* findVariable(const ComponentInfo& info, const std::string& name) noexcept {
  for (const auto& v : info.variables)
    if (v.name == name) return &v;
  return nullptr;
}

inline const Port* findPort(const ComponentInfo& info, const std::string& name) noexcept {
  for (const auto& p : info.ports)
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace mechsim::host
