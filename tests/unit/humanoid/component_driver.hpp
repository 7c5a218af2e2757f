#pragma once
// Drives a mechsim Component by variable name in tests (no host): set by name, get by name.
#include <gtest/gtest.h>

#include <string>

#include "mechsim/component.hpp"

namespace mechsim::test {

inline ValueRef ref(const Component& c, const std::string& name) {
  for (const auto& v : c.info().variables)
    if (v.name == name) return v.valueRef;
  ADD_FAILURE() << c.info().kind << " has no variable '" << name << "'";
  return 0;
}

inline Status set(Component& c, const std::string& name, double value) {
  const ValueRef r = ref(c, name);
  return c.setReal(&r, 1, &value);
}

inline double get(Component& c, const std::string& name) {
  const ValueRef r = ref(c, name);
  double value = 0.0;
  EXPECT_EQ(c.getReal(&r, 1, &value), Status::ok) << c.lastMessage();
  return value;
}

inline void start(Component& c, double t0 = 0.0, double tStop = 1.0) {
  ASSERT_EQ(c.enterInitialization(1e-8, t0, tStop), Status::ok) << c.lastMessage();
  ASSERT_EQ(c.exitInitialization(), Status::ok) << c.lastMessage();
}

}  // namespace mechsim::test
