// sdk::ParameterTable, NamedParameterSets and ModelParameters on a small model of four parameters:
// the variables each row becomes, the override rule (a value the user gives replaces the chosen
// set's, also when it equals the first set's start value), table order, the range and item checks
// and the unknown-set message.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "mechsim/core/error.hpp"
#include "mechsim/sdk/model_parameters.hpp"

namespace {

using mechsim::Status;
using mechsim::ValueRef;
using mechsim::VariableType;

// A link of a length and a mass; `scale` multiplies both (as a humanoid's mass.total scales bodies).
struct Link {
  double length = 1.0, mass = 2.0;
  bool damped = false;
  int mode = 0;
};

mechsim::sdk::ParameterTable<Link> linkTable() {
  mechsim::sdk::ParameterTable<Link> t;
  t.real("scale", "1", "scales length and mass", [](const Link&) { return 1.0; },
         [](Link& l, double s) {
           l.length *= s;
           l.mass *= s;
         },
         0.0);
  t.real("length", "m", "link length", [](const Link& l) { return l.length; }, [](Link& l, double v) { l.length = v; },
         0.0, 10.0);
  t.boolean("damped", "joint damping on", [](const Link& l) { return l.damped ? 1.0 : 0.0; },
            [](Link& l, double v) { l.damped = v != 0.0; });
  t.enumeration("mode", "how it is driven", {{"torque", 0, ""}, {"speed", 1, ""}},
                [](const Link& l) { return static_cast<double>(l.mode); },
                [](Link& l, double v) { l.mode = static_cast<int>(v); });
  return t;
}

mechsim::sdk::NamedParameterSets<Link> linkSets() {
  return mechsim::sdk::NamedParameterSets<Link>()
      .add("short", "a 1 m link", [] { return Link{}; })
      .add("long", "a 3 m damped link driven by speed", [] { return Link{3.0, 2.0, true, 1}; });
}

class LinkComponent : public mechsim::sdk::ComponentBase {
 public:
  LinkComponent() : ComponentBase("test.link", "a link's parameters"), parameters(linkTable(), linkSets()) {
    parameters.declare(*this, "named set");
  }
  ValueRef ref(const std::string& name) const {
    for (const auto& v : info().variables)
      if (v.name == name) return v.valueRef;
    throw std::runtime_error("no variable " + name);
  }
  Link resolved() const { return parameters.resolve(*this); }
  mechsim::sdk::ModelParameters<Link> parameters;

 private:
  void step(double, double) override {}
};

const mechsim::VariableInfo& variable(const LinkComponent& c, const std::string& name) {
  for (const auto& v : c.info().variables)
    if (v.name == name) return v;
  throw std::runtime_error("no variable " + name);
}

TEST(ModelParameters, EachRowBecomesAVariableStartingAtTheFirstSet) {
  const LinkComponent c;
  EXPECT_EQ(variable(c, "parameter_set").type, VariableType::enumeration);
  ASSERT_EQ(variable(c, "parameter_set").items.size(), 2u);
  EXPECT_EQ(variable(c, "parameter_set").items[1].name, "long");
  EXPECT_EQ(variable(c, "parameter_set").items[1].description, "a 3 m damped link driven by speed");
  EXPECT_EQ(variable(c, "length").unit, "m");
  EXPECT_EQ(std::get<double>(variable(c, "length").start), 1.0);
  EXPECT_EQ(variable(c, "damped").type, VariableType::boolean);
  EXPECT_EQ(std::get<bool>(variable(c, "damped").start), false);
  EXPECT_EQ(variable(c, "mode").type, VariableType::enumeration);
  EXPECT_NE(variable(c, "length").description.find("overrides the chosen parameter_set"), std::string::npos);
}

TEST(ModelParameters, AGivenValueOverridesTheChosenSetWhateverItIs) {
  LinkComponent c;
  const std::int64_t longSet = 1;
  const ValueRef set = c.ref("parameter_set");
  ASSERT_EQ(c.setInt64(&set, 1, &longSet), Status::ok);
  Link l = c.resolved();
  EXPECT_EQ(l.length, 3.0);  // nothing given: the set's values
  EXPECT_TRUE(l.damped);
  EXPECT_EQ(l.mode, 1);

  // The first set's values, which are also the variables' start values, still override `long`.
  const ValueRef length = c.ref("length"), damped = c.ref("damped"), mode = c.ref("mode");
  const double one = 1.0;
  const bool off = false;
  const std::int64_t torque = 0;
  ASSERT_EQ(c.setReal(&length, 1, &one), Status::ok);
  ASSERT_EQ(c.setBoolean(&damped, 1, &off), Status::ok);
  ASSERT_EQ(c.setInt64(&mode, 1, &torque), Status::ok);
  l = c.resolved();
  EXPECT_EQ(l.length, 1.0);
  EXPECT_FALSE(l.damped);
  EXPECT_EQ(l.mode, 0);
  EXPECT_EQ(l.mass, 2.0);  // not given: the set's
}

TEST(ModelParameters, GivenValuesApplyInTableOrder) {
  LinkComponent c;
  const ValueRef scale = c.ref("scale"), length = c.ref("length");
  const double two = 2.0, half = 0.5;
  ASSERT_EQ(c.setReal(&length, 1, &half), Status::ok);
  ASSERT_EQ(c.setReal(&scale, 1, &two), Status::ok);
  const Link l = c.resolved();
  EXPECT_EQ(l.mass, 4.0);    // scaled
  EXPECT_EQ(l.length, 0.5);  // given after the scale in the table: wins whatever order it was set in
}

TEST(ModelParameters, OutOfRangeValuesAndUnknownSetsAreNamed) {
  LinkComponent c;
  const ValueRef length = c.ref("length");
  const double tooLong = 12.0;
  ASSERT_EQ(c.setReal(&length, 1, &tooLong), Status::ok);
  try {
    c.resolved();
    FAIL() << "a length of 12 m passed";
  } catch (const mechsim::core::InvalidInputError& e) {
    EXPECT_EQ(std::string(e.what()), "parameter 'length' = 12 is outside [0, 10] m");
  }
  const auto table = linkTable();
  EXPECT_THROW(table.apply(Link{}, {std::nullopt, std::nullopt, 0.5, std::nullopt}), mechsim::core::InvalidInputError);
  EXPECT_THROW(table.apply(Link{}, {std::nullopt, std::nullopt, std::nullopt, 2.0}), mechsim::core::InvalidInputError);
  EXPECT_THROW(table.apply(Link{}, {1.0}), mechsim::core::InvalidInputError);  // one value for four rows
  try {
    linkSets().make("medium");
    FAIL() << "an unknown set was made";
  } catch (const mechsim::core::InvalidInputError& e) {
    EXPECT_EQ(std::string(e.what()), "unknown parameter set 'medium' (known: short, long)");
  }
  EXPECT_EQ(table.without({"scale", "mode"}).rows().size(), 2u);
  EXPECT_THROW(linkSets().make(std::size_t{2}), mechsim::core::InvalidInputError);  // two sets: 0 and 1
  auto twice = linkTable();
  EXPECT_THROW(twice.boolean("damped", "again", [](const Link&) { return 0.0; }, [](Link&, double) {}),
               mechsim::core::InvalidInputError);
}

}  // namespace
