#pragma once
// A mechanism's model parameters, declared once: ParameterTable lists each settable value of a
// parameter struct P (name, unit, description, accessor, accepted range), NamedParameterSets the
// named sets a component starts from. ModelParameters (model_parameters.hpp) turns both into
// component variables; the Mechanism contract uses the same sets.
//
// The one override rule: a parameter given by the user replaces the chosen set's value, whatever
// that value is; one not given keeps the set's. apply() writes the given values in table order, so
// a row may depend on an earlier one (e.g. a total mass that scales every body, then one body's).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "mechsim/core/error.hpp"
#include "mechsim/variable.hpp"

namespace mechsim::sdk {

template <class P>
class ParameterTable {
 public:
  enum class Kind { real, boolean, enumeration };
  struct Row {
    std::string name, unit, description;
    std::function<double(const P&)> get;  // booleans as 0/1, enumerations as their item's value
    std::function<void(P&, double)> set;
    Kind kind = Kind::real;
    std::vector<EnumerationItem> items;  // enumeration only
    double min = -std::numeric_limits<double>::infinity();  // real only: accepted range, inclusive
    double max = std::numeric_limits<double>::infinity();
  };

  ParameterTable& real(std::string name, std::string unit, std::string description, std::function<double(const P&)> get,
                       std::function<void(P&, double)> set, double min = -std::numeric_limits<double>::infinity(),
                       double max = std::numeric_limits<double>::infinity()) {
    Row row = make(std::move(name), std::move(description), std::move(get), std::move(set), Kind::real);
    row.unit = std::move(unit);
    row.min = min;
    row.max = max;
    return add(std::move(row));
  }
  ParameterTable& boolean(std::string name, std::string description, std::function<double(const P&)> get,
                          std::function<void(P&, double)> set) {
    return add(make(std::move(name), std::move(description), std::move(get), std::move(set), Kind::boolean));
  }
  ParameterTable& enumeration(std::string name, std::string description, std::vector<EnumerationItem> items,
                              std::function<double(const P&)> get, std::function<void(P&, double)> set) {
    Row row = make(std::move(name), std::move(description), std::move(get), std::move(set), Kind::enumeration);
    row.items = std::move(items);
    return add(std::move(row));
  }

  const std::vector<Row>& rows() const noexcept { return rows_; }
  // This table without the rows named in `names` (e.g. values a component takes as inputs instead).
  ParameterTable without(const std::vector<std::string>& names) const {
    ParameterTable t;
    for (const Row& r : rows_)
      if (std::find(names.begin(), names.end(), r.name) == names.end()) t.rows_.push_back(r);
    return t;
  }

  // `chosen` with given[k] written through row k wherever it holds a value, in table order. Throws
  // InvalidInputError naming the parameter for a value outside its range or items.
  P apply(P chosen, const std::vector<std::optional<double>>& given) const {
    if (given.size() != rows_.size())
      throw core::InvalidInputError("ParameterTable::apply: " + std::to_string(given.size()) + " values for " +
                                    std::to_string(rows_.size()) + " rows");
    for (std::size_t k = 0; k < rows_.size(); ++k)
      if (given[k]) {
        check(rows_[k], *given[k]);
        rows_[k].set(chosen, *given[k]);
      }
    return chosen;
  }

 private:
  static Row make(std::string name, std::string description, std::function<double(const P&)> get,
                  std::function<void(P&, double)> set, Kind kind) {
    Row row;
    row.name = std::move(name);
    row.description = std::move(description);
    row.get = std::move(get);
    row.set = std::move(set);
    row.kind = kind;
    return row;
  }
  ParameterTable& add(Row row) {
    for (const Row& r : rows_)
      if (r.name == row.name) throw core::InvalidInputError("ParameterTable: parameter '" + row.name + "' declared twice");
    rows_.push_back(std::move(row));
    return *this;
  }
  static void check(const Row& row, double value) {
    std::ostringstream why;
    if (row.kind == Kind::real && !(value >= row.min && value <= row.max))
      why << "parameter '" << row.name << "' = " << value << " is outside [" << row.min << ", " << row.max << "]"
          << (row.unit.empty() ? "" : " " + row.unit);
    if (row.kind == Kind::boolean && value != 0.0 && value != 1.0)
      why << "parameter '" << row.name << "' = " << value << " is not a Boolean (0 or 1)";
    if (row.kind == Kind::enumeration &&
        std::none_of(row.items.begin(), row.items.end(), [&](const EnumerationItem& i) { return i.value == value; }))
      why << "parameter '" << row.name << "' = " << value << " is none of its items";
    if (!why.str().empty()) throw core::InvalidInputError(why.str());
  }

  std::vector<Row> rows_;
};

template <class P>
class NamedParameterSets {
 public:
  NamedParameterSets& add(std::string name, std::string description, std::function<P()> make) {
    sets_.push_back({std::move(name), std::move(description), std::move(make)});
    return *this;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const Set& s : sets_) n.push_back(s.name);
    return n;
  }
  // The items of a `parameter_set` Enumeration: the sets in order, valued 0, 1, ...
  std::vector<EnumerationItem> items() const {
    std::vector<EnumerationItem> items;
    for (std::size_t k = 0; k < sets_.size(); ++k)
      items.push_back({sets_[k].name, static_cast<std::int64_t>(k), sets_[k].description});
    return items;
  }
  // Throws InvalidInputError naming the known sets for an unknown name or index.
  P make(const std::string& name) const {
    for (const Set& s : sets_)
      if (s.name == name) return s.make();
    throw core::InvalidInputError("unknown parameter set '" + name + "' (known: " + known() + ")");
  }
  P make(std::size_t index) const {
    if (index < sets_.size()) return sets_[index].make();
    throw core::InvalidInputError("parameter set index " + std::to_string(index) + " out of range (known: " + known() + ")");
  }

 private:
  struct Set {
    std::string name, description;
    std::function<P()> make;
  };
  std::string known() const {
    std::string k;
    for (const Set& s : sets_) k += (k.empty() ? "" : ", ") + s.name;
    return k;
  }
  std::vector<Set> sets_;
};

}  // namespace mechsim::sdk
