#include "si_units.hpp"

#include <cctype>
#include <set>

namespace mechsim::conformance {

namespace {

// SI base and derived units that mechanisms use; prefixed forms are deliberately absent (code is SI).
const std::set<std::string>& symbols() {
  static const std::set<std::string> s = {"m", "s", "kg", "rad", "sr", "N", "J", "W", "Pa", "Hz",
                                          "K", "A", "V", "mol", "cd", "C", "Ohm", "T", "Wb"};
  return s;
}

// One factor: a symbol with an optional exponent ("m2", "s-2", "m^3"), or "1".
bool isFactor(const std::string& f, std::string& why) {
  if (f == "1") return true;
  std::size_t end = 0;
  while (end < f.size() && std::isalpha(static_cast<unsigned char>(f[end]))) ++end;
  const std::string symbol = f.substr(0, end);
  if (symbols().count(symbol) == 0) {
    why = "'" + (symbol.empty() ? f : symbol) + "' is not an SI unit symbol";
    return false;
  }
  std::string exponent = f.substr(end);
  if (!exponent.empty() && exponent[0] == '^') exponent.erase(0, 1);
  if (!exponent.empty() && exponent[0] == '-') exponent.erase(0, 1);
  if (f.size() > end && exponent.empty()) {
    why = "'" + f + "' has an empty exponent";
    return false;
  }
  for (char c : exponent)
    if (!std::isdigit(static_cast<unsigned char>(c))) {
      why = "'" + f + "' has a malformed exponent";
      return false;
    }
  return true;
}

}  // namespace

bool isSiUnit(const std::string& unit, std::string& why) {
  if (unit.empty()) {
    why = "no unit (write \"1\" for a dimensionless quantity)";
    return false;
  }
  std::size_t start = 0;
  for (std::size_t i = 0; i <= unit.size(); ++i) {
    if (i < unit.size() && unit[i] != '.' && unit[i] != '/') continue;
    if (!isFactor(unit.substr(start, i - start), why)) {
      why = "unit \"" + unit + "\": " + why;
      return false;
    }
    start = i + 1;
  }
  return true;
}

}  // namespace mechsim::conformance
