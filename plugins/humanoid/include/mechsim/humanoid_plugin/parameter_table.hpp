#pragma once
// The humanoid model parameters as the components offer them: the scalar keys of humanoid.md §6.6
// (HumanoidParameters::set names), the choices among them as Enumerations whose item values are
// the numbers set() takes. mass.total is the first row, so that keys given with it win over its
// scaling (ParameterTable::apply writes in table order). The sets are those of humanoid.md §6.5.
#include "mechsim/humanoid/parameters.hpp"
#include "mechsim/sdk/parameter_table.hpp"

namespace mechsim::humanoid_plugin {

const sdk::ParameterTable<humanoid::HumanoidParameters>& parameterTable();
const sdk::NamedParameterSets<humanoid::HumanoidParameters>& parameterSets();

}  // namespace mechsim::humanoid_plugin
