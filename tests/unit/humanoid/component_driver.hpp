#pragma once
// Drives a mechsim Component by variable name in tests (no host): set by name, get by name.
#include <gtest/gtest.h>

#include <string>

#include "mechsim/component.hpp"
#include "mechsim/value.hpp"

namespace mechsim::test {

inline ValueRef ref(const Component& c, const std::string& name) {
  for (const auto& v : c.info().variables)
    if (v.name == name) return v.valueRef;
  ADD_FAILURE() << c.info().kind << " has no variable '" << name << "'";
  return 0;
}

// By number, whatever the variable's type (value.hpp fromNumber/toNumber).
inline Status set(Component& c, const std::string& name, double value) {
  const VariableInfo& v = c.info().variables.at(ref(c, name));
  return setValue(c, v, fromNumber(v, value));
}

inline double get(Component& c, const std::string& name) {
  const VariableInfo& v = c.info().variables.at(ref(c, name));
  Value value;
  EXPECT_EQ(getValue(c, v, value), Status::ok) << c.lastMessage();
  return toNumber(value);
}

inline void start(Component& c, double t0 = 0.0, double tStop = 1.0) {
  ASSERT_EQ(c.enterInitialization(1e-8, t0, tStop), Status::ok) << c.lastMessage();
  ASSERT_EQ(c.exitInitialization(), Status::ok) << c.lastMessage();
}

}  // namespace mechsim::test
