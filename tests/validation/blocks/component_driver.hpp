#pragma once
// Drives a Component through its public interface by variable name, failing the test with the
// component's message when a call does not succeed.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "mechsim/component.hpp"
#include "mechsim/value.hpp"

namespace mechsim::test {

inline ValueRef valueRef(const Component& c, const std::string& name) {
  for (const auto& v : c.info().variables)
    if (v.name == name) return v.valueRef;
  throw std::invalid_argument(c.info().kind + " has no variable '" + name + "'");
}

inline const Port& port(const Component& c, const std::string& name) {
  for (const auto& p : c.info().ports)
    if (p.name == name) return p;
  throw std::invalid_argument(c.info().kind + " has no port '" + name + "'");
}

// By number, whatever the variable's type (value.hpp fromNumber/toNumber).
inline void set(Component& c, const std::string& name, double value) {
  const VariableInfo& v = c.info().variables.at(valueRef(c, name));
  ASSERT_EQ(setValue(c, v, fromNumber(v, value)), Status::ok) << c.lastMessage();
}

inline double get(Component& c, const std::string& name) {
  const VariableInfo& v = c.info().variables.at(valueRef(c, name));
  Value value;
  EXPECT_EQ(getValue(c, v, value), Status::ok) << c.lastMessage();
  return toNumber(value);
}

inline std::vector<double> getPort(Component& c, const std::string& name) {
  const Port& p = port(c, name);
  std::vector<double> values(p.elements.size());
  EXPECT_EQ(c.getReal(p.elements.data(), p.elements.size(), values.data()), Status::ok) << c.lastMessage();
  return values;
}

inline void setPort(Component& c, const std::string& name, const std::vector<double>& values) {
  const Port& p = port(c, name);
  ASSERT_EQ(p.elements.size(), values.size()) << name;
  ASSERT_EQ(c.setReal(p.elements.data(), p.elements.size(), values.data()), Status::ok) << c.lastMessage();
}

}  // namespace mechsim::test
