#include "mechsim/fmi/si_units.hpp"

#include <cctype>
#include <map>
#include <stdexcept>

namespace mechsim::fmi {

namespace {

BaseUnit unit(int kg, int m, int s, int a = 0, int k = 0, int mol = 0, int cd = 0, int rad = 0) {
  return BaseUnit{{kg, m, s, a, k, mol, cd, rad}};
}

// The SI base units (and rad, which FMI treats as one) and the derived units with special names.
const std::map<std::string, BaseUnit>& symbols() {
  static const std::map<std::string, BaseUnit> table = {
      {"kg", unit(1, 0, 0)},        {"m", unit(0, 1, 0)},          {"s", unit(0, 0, 1)},
      {"A", unit(0, 0, 0, 1)},      {"K", unit(0, 0, 0, 0, 1)},    {"mol", unit(0, 0, 0, 0, 0, 1)},
      {"cd", unit(0, 0, 0, 0, 0, 0, 1)}, {"rad", unit(0, 0, 0, 0, 0, 0, 0, 1)},
      {"Hz", unit(0, 0, -1)},       {"N", unit(1, 1, -2)},         {"Pa", unit(1, -1, -2)},
      {"J", unit(1, 2, -2)},        {"W", unit(1, 2, -3)},         {"V", unit(1, 2, -3, -1)},
      {"C", unit(0, 0, 1, 1)},
  };
  return table;
}

void addProduct(const std::string& symbol, const std::string& product, int sign, BaseUnit& result) {
  if (product == "1") return;
  std::size_t begin = 0;
  while (begin <= product.size()) {
    const std::size_t end = std::min(product.find('.', begin), product.size());
    const std::string factor = product.substr(begin, end - begin);
    std::size_t digits = factor.size();
    while (digits > 0 && (std::isdigit(static_cast<unsigned char>(factor[digits - 1])) || factor[digits - 1] == '-'))
      --digits;
    const std::string name = factor.substr(0, digits);
    const auto found = symbols().find(name);
    if (found == symbols().end())
      throw std::invalid_argument("unit '" + symbol + "': unknown symbol '" + (name.empty() ? factor : name) + "'");
    int exponent = 1;
    if (digits < factor.size()) {
      try {
        std::size_t used = 0;
        exponent = std::stoi(factor.substr(digits), &used);
        if (used != factor.size() - digits) throw std::invalid_argument("trailing");
      } catch (const std::exception&) {
        throw std::invalid_argument("unit '" + symbol + "': bad exponent in '" + factor + "'");
      }
    }
    for (std::size_t i = 0; i < result.exponents.size(); ++i)
      result.exponents[i] += sign * exponent * found->second.exponents[i];
    begin = end + 1;
  }
}

}  // namespace

BaseUnit baseUnitOf(const std::string& symbol) {
  if (symbol.empty()) throw std::invalid_argument("empty unit symbol");
  const std::size_t slash = symbol.find('/');
  if (slash != std::string::npos && symbol.find('/', slash + 1) != std::string::npos)
    throw std::invalid_argument("unit '" + symbol + "': more than one '/'");
  BaseUnit result;
  addProduct(symbol, symbol.substr(0, slash), 1, result);
  if (slash != std::string::npos) addProduct(symbol, symbol.substr(slash + 1), -1, result);
  return result;
}

}  // namespace mechsim::fmi
