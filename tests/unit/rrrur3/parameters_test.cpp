// The model's parameter names and their SI units (rrrur3.md §4): each kind of quantity of Table
// 2.6.1 by hand, every settable name with one of them, per-chain names as their chain-wide symbol.
#include <gtest/gtest.h>

#include <set>

#include "mechsim/core/error.hpp"
#include "mechsim/rrrur3/parameters.hpp"

namespace mechsim::rrrur3 {
namespace {

TEST(Rrrur3Parameters, EveryNameHasItsSiUnit) {
  const std::pair<const char*, const char*> expected[] = {
      {"h21", "m"},          {"beta32", "rad"},      {"chain2.beta1615", "rad"}, {"m3", "kg"},
      {"chain3.m1", "kg"},   {"m5", "kg"},           {"xG2", "m"},               {"zG5", "m"},
      {"x57", "m"},          {"link_radius", "m"},   {"g", "m/s2"},              {"thesis_z57", "1"}};
  for (const auto& [name, unit] : expected) EXPECT_EQ(Parameters::unit(name), unit) << name;
  const std::set<std::string> si = {"m", "rad", "kg", "m/s2", "1"};
  for (const auto& name : Parameters::names()) EXPECT_TRUE(si.count(Parameters::unit(name))) << name;
  EXPECT_THROW(Parameters::unit("h22"), core::InvalidInputError);
  EXPECT_THROW(Parameters::unit("chain4.h21"), core::InvalidInputError);
}

}  // namespace
}  // namespace mechsim::rrrur3
