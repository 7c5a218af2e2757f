// The override rule on the three mechanisms' parameter tables, for every parameter set and every
// row: a value given replaces the set's whatever it is (the set's own value, another set's value,
// or a value of neither), and giving every row its own value changes nothing. Read back through
// each row's accessor, which reads the model's parameter struct. Relative tolerance 1e-12: only
// humanoid's mass.total is computed (a sum of body masses, rescaled), every other value is copied.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "mechsim/humanoid_plugin/parameter_table.hpp"
#include "mechsim/rrrur3_plugin/parameter_table.hpp"
#include "mechsim/rus6_plugin/parameter_table.hpp"

namespace {

using mechsim::sdk::NamedParameterSets;
using mechsim::sdk::ParameterTable;

bool near(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); }

// A value of the row that no set need have: another item, the other Boolean, or a real moved by 1 %.
template <class P>
double otherValue(const typename ParameterTable<P>::Row& row, double v) {
  using Kind = typename ParameterTable<P>::Kind;
  if (row.kind == Kind::boolean) return v == 0.0 ? 1.0 : 0.0;
  if (row.kind == Kind::enumeration) {
    for (const auto& item : row.items)
      if (static_cast<double>(item.value) != v) return static_cast<double>(item.value);
  }
  return v == 0.0 ? 0.01 : 1.01 * v;
}

template <class P>
void expectEveryGivenValueOverridesEverySet(const ParameterTable<P>& table, const NamedParameterSets<P>& sets) {
  const auto& rows = table.rows();
  const std::vector<std::string> names = sets.names();
  ASSERT_GE(names.size(), 2u);
  for (const std::string& setName : names) {
    const P chosen = sets.make(setName);
    std::vector<std::optional<double>> own;
    for (const auto& row : rows) own.push_back(row.get(chosen));
    const P unchanged = table.apply(chosen, own);
    for (const auto& row : rows)
      EXPECT_TRUE(near(row.get(unchanged), row.get(chosen))) << setName << ": " << row.name << " given its own value";

    for (std::size_t k = 0; k < rows.size(); ++k) {
      std::vector<double> values;
      for (const std::string& other : names) values.push_back(rows[k].get(sets.make(other)));
      values.push_back(otherValue<P>(rows[k], rows[k].get(chosen)));
      for (double v : values) {
        std::vector<std::optional<double>> given(rows.size());
        given[k] = v;
        const double read = rows[k].get(table.apply(chosen, given));
        EXPECT_TRUE(near(read, v)) << setName << ": " << rows[k].name << " given " << v << " reads " << read;
      }
    }
  }
}

TEST(MechanismParameterTables, Rus6GivenValuesOverrideEverySet) {
  expectEveryGivenValueOverridesEverySet(mechsim::rus6_plugin::parameterTable(), mechsim::rus6_plugin::parameterSets());
}

TEST(MechanismParameterTables, Rrrur3GivenValuesOverrideEverySet) {
  expectEveryGivenValueOverridesEverySet(mechsim::rrrur3_plugin::parameterTable(), mechsim::rrrur3_plugin::parameterSets());
}

TEST(MechanismParameterTables, HumanoidGivenValuesOverrideEverySet) {
  expectEveryGivenValueOverridesEverySet(mechsim::humanoid_plugin::parameterTable(),
                                         mechsim::humanoid_plugin::parameterSets());
}

// Units come from the models; a few checked by hand against the mechanism documents.
TEST(MechanismParameterTables, UnitsAreTheModelsOwn) {
  auto unitOf = [](const auto& table, const std::string& name) {
    for (const auto& row : table.rows())
      if (row.name == name) return row.unit;
    return std::string("(no row)");
  };
  EXPECT_EQ(unitOf(mechsim::rus6_plugin::parameterTable(), "I_pp.xy"), "kg.m2");
  EXPECT_EQ(unitOf(mechsim::rus6_plugin::parameterTable(), "leg4.delta13"), "rad");
  EXPECT_EQ(unitOf(mechsim::rus6_plugin::parameterTable(), "d6"), "(no row)");  // the every-leg alias
  EXPECT_EQ(unitOf(mechsim::rrrur3_plugin::parameterTable(), "beta1716"), "rad");
  EXPECT_EQ(unitOf(mechsim::rrrur3_plugin::parameterTable(), "m5"), "kg");
  EXPECT_EQ(unitOf(mechsim::humanoid_plugin::parameterTable(), "gravity"), "m/s2");
}

}  // namespace
