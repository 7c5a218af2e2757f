#pragma once
// ModelParameters: a mechanism's ParameterTable and NamedParameterSets as component variables, with
// the one override rule (parameter_table.hpp). declare() adds the Enumeration `parameter_set` (its
// items the sets, start the first) and a variable per row, Float64 with the row's unit, Boolean or
// Enumeration, its start value from the first set; resolve() builds the parameters the component
// runs with: the chosen set, then every row the user set, whatever the value.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mechsim/sdk/component_base.hpp"
#include "mechsim/sdk/parameter_table.hpp"

namespace mechsim::sdk {

template <class P>
class ModelParameters {
 public:
  ModelParameters(ParameterTable<P> table, NamedParameterSets<P> sets)
      : table_(std::move(table)), sets_(std::move(sets)), slots_(table_.rows().size()) {}
  // The variables bind to members: neither copied nor moved once declared.
  ModelParameters(const ModelParameters&) = delete;
  ModelParameters& operator=(const ModelParameters&) = delete;

  // Call once, from the component's constructor. `setDescription` describes parameter_set.
  void declare(ComponentBase& component, const std::string& setDescription) {
    component.asEnumeration(component.addParameter("parameter_set", &chosenSet_, setDescription), sets_.items());
    const P start = sets_.make(std::size_t{0});
    const std::vector<typename ParameterTable<P>::Row>& rows = table_.rows();
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const auto& row = rows[k];
      Slot& slot = slots_[k];
      const double value = row.get(start);
      const std::string description = row.description + "; overrides the chosen parameter_set when given";
      switch (row.kind) {
        case ParameterTable<P>::Kind::real:
          slot.real = value;
          slot.ref = component.addParameter(row.name, &slot.real, row.unit, description);
          break;
        case ParameterTable<P>::Kind::boolean:
          slot.flag = value != 0.0;
          slot.ref = component.addParameter(row.name, &slot.flag, description);
          break;
        case ParameterTable<P>::Kind::enumeration:
          slot.item = static_cast<std::int64_t>(value);
          slot.ref = component.asEnumeration(component.addParameter(row.name, &slot.item, description), row.items);
          break;
      }
    }
  }

  // The chosen set with every row the user set written over it. Throws InvalidInputError naming a
  // parameter outside its range.
  P resolve(const ComponentBase& component) const {
    std::vector<std::optional<double>> given(slots_.size());
    const std::vector<typename ParameterTable<P>::Row>& rows = table_.rows();
    for (std::size_t k = 0; k < slots_.size(); ++k) {
      if (!component.isExplicitlySet(slots_[k].ref)) continue;
      switch (rows[k].kind) {
        case ParameterTable<P>::Kind::real: given[k] = slots_[k].real; break;
        case ParameterTable<P>::Kind::boolean: given[k] = slots_[k].flag ? 1.0 : 0.0; break;
        case ParameterTable<P>::Kind::enumeration: given[k] = static_cast<double>(slots_[k].item); break;
      }
    }
    return table_.apply(sets_.make(static_cast<std::size_t>(chosenSet_)), given);
  }

 private:
  struct Slot {
    double real = 0.0;
    bool flag = false;
    std::int64_t item = 0;
    ValueRef ref = 0;
  };
  ParameterTable<P> table_;
  NamedParameterSets<P> sets_;
  std::int64_t chosenSet_ = 0;
  std::vector<Slot> slots_;  // sized once: the variables bind to its elements
};

}  // namespace mechsim::sdk
