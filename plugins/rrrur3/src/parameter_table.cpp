#include "mechsim/rrrur3_plugin/parameter_table.hpp"

#include <limits>
#include <string>

namespace mechsim::rrrur3_plugin {

namespace {

sdk::ParameterTable<rrrur3::Parameters> makeTable() {
  const char* const chainWide[] = {
      "h21", "beta32", "h43", "h65", "h87", "h109", "h1312", "h1514", "beta1716", "m1", "m2", "m3", "m4",
      "xG1", "yG1", "zG1", "xG2", "yG2", "zG2", "xG3", "yG3", "zG3", "xG4", "yG4", "zG4", "link_radius",
      "m5", "xG5", "yG5", "zG5", "g"};
  const char* const options[] = {"thesis_z57", "platform_cog_at_centre", "fe_world_fixed"};  // rrrur3.md §4.2
  sdk::ParameterTable<rrrur3::Parameters> table;
  auto get = [](std::string name) { return [name](const rrrur3::Parameters& p) { return p.get(name); }; };
  auto set = [](std::string name) { return [name](rrrur3::Parameters& p, double v) { p.set(name, v); }; };
  for (const char* name : chainWide)
    table.real(name, rrrur3::Parameters::unit(name), "rrrur3 model parameter (docs/mechanisms/rrrur3.md §4), all chains",
               get(name), set(name), std::string(name) == "g" ? 0.0 : -std::numeric_limits<double>::infinity());
  for (const char* name : options)
    table.boolean(name, "rrrur3 model option (docs/mechanisms/rrrur3.md §4.2), all chains", get(name), set(name));
  return table;
}

}  // namespace

const sdk::ParameterTable<rrrur3::Parameters>& parameterTable() {
  static const sdk::ParameterTable<rrrur3::Parameters> table = makeTable();
  return table;
}

const sdk::NamedParameterSets<rrrur3::Parameters>& parameterSets() {
  static const sdk::NamedParameterSets<rrrur3::Parameters> sets =
      sdk::NamedParameterSets<rrrur3::Parameters>()
          .add("default", "Table 2.6.1 with the decisions of rrrur3.md §4.2 (§4.3)",
               [] { return rrrur3::Parameters::named("default"); })
          .add("thesis", "the thesis's own equations where they differ: the printed z57 lever, G5 at the platform centre",
               [] { return rrrur3::Parameters::named("thesis"); });
  return sets;
}

}  // namespace mechsim::rrrur3_plugin
