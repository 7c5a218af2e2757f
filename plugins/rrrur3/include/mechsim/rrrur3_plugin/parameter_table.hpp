#pragma once
// The rrrur3 model parameters as the components offer them (docs/mechanisms/rrrur3.md §4): every
// chain-wide parameter of models/rrrur3 by name (h65, m1, g, ...), units from
// rrrur3::Parameters::unit, then the model's on/off options (thesis_z57, platform_cog_at_centre,
// fe_world_fixed) as Booleans. Chain-specific values stay with the Mechanism contract's
// setParameter.
#include "mechsim/rrrur3/parameters.hpp"
#include "mechsim/sdk/parameter_table.hpp"

namespace mechsim::rrrur3_plugin {

const sdk::ParameterTable<rrrur3::Parameters>& parameterTable();
const sdk::NamedParameterSets<rrrur3::Parameters>& parameterSets();

}  // namespace mechsim::rrrur3_plugin
