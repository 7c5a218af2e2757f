#pragma once
// The rus6 model parameters as the components offer them (docs/mechanisms/rus6.md §4): one row per
// name rus6::setParameter accepts, per-leg values one leg at a time (leg1.d3 ... leg6.d3, not the
// alias d3 that sets all six); units from rus6::parameterUnit.
#include "mechsim/rus6/parameters.hpp"
#include "mechsim/sdk/parameter_table.hpp"

namespace mechsim::rus6_plugin {

const sdk::ParameterTable<rus6::Parameters>& parameterTable();
const sdk::NamedParameterSets<rus6::Parameters>& parameterSets();

}  // namespace mechsim::rus6_plugin
