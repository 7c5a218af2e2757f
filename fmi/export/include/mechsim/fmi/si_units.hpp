#pragma once
// SI base-unit exponents of a mechsim unit symbol, for modelDescription.xml UnitDefinitions.
// Symbols are products of factors separated by '.', optionally divided by one '/', each factor a
// symbol with an integer exponent: "N.m", "m/s", "rad/s2", "1/s2", "kg.m2", "1".
#include <array>
#include <string>

namespace mechsim::fmi {

// Exponents of kg, m, s, A, K, mol, cd, rad (FMI BaseUnit attributes, in this order).
struct BaseUnit {
  std::array<int, 8> exponents{};
  bool operator==(const BaseUnit& o) const { return exponents == o.exponents; }
};
inline constexpr const char* kBaseUnitNames[8] = {"kg", "m", "s", "A", "K", "mol", "cd", "rad"};

// Throws std::invalid_argument naming the symbol and the part that is not understood.
BaseUnit baseUnitOf(const std::string& symbol);

}  // namespace mechsim::fmi
