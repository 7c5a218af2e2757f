#include "mechsim/rus6_plugin/parameter_table.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <utility>

namespace mechsim::rus6_plugin {

namespace {

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// What a name stands for, by its family (docs/mechanisms/rus6.md §4.1 to §4.5).
std::string describe(const std::string& fullName) {
  // A leg's own value: "leg3.d6" is d6 of leg 3.
  const bool perLeg = startsWith(fullName, "leg") && fullName.size() > 5 && fullName[4] == '.';
  const std::string name = perLeg ? fullName.substr(5) : fullName;
  const std::pair<const char*, const char*> families[] = {
      {"g", "gravity along world -z"},
      {"f_t", "tool force along world -z (§4.3)"},
      {"m_t", "tool moment about world -z (§4.3)"},
      {"m2", "crank mass"},
      {"m3", "rod mass"},
      {"m_p", "platform mass"},
      {"m_c", "mass of body c (the tool)"},
      {"d_G2", "crank CoM offset along the crank"},
      {"d_G3", "rod CoM offset along the rod"},
      {"d3", "base radius (origin to R centre)"},
      {"d6", "crank length (R to U)"},
      {"d9", "rod length (U to S)"},
      {"d14", "platform radius (R_p to S)"},
      {"delta2", "angle delta_2 (§4.1)"},
      {"delta4", "angle delta_4 (§4.1)"},
      {"delta13", "angle delta_13 (§4.1)"},
      {"l_", "dependent moment arm (§4.5: must agree with the primaries)"},
      {"I25.", "crank inertia, frame 5, about G2"},
      {"I38.", "rod inertia, frame 8, about G3"},
      {"I_pp.", "platform inertia, frame p, about R_p"},
      {"I_cp.", "inertia of body c, frame p, about its CoM"},
      {"l_t.", "tool-force point, frame p"},
      {"l_f.", "CoM of body c, frame p"},
      {"eps_", "singularity threshold (§5.8)"}};
  const char* found = "rus6 model parameter";
  std::size_t longest = 0;
  for (const auto& [family, text] : families) {
    const std::string f = family;
    const bool match = f.back() == '.' || f.back() == '_' ? startsWith(name, f) : name == f;
    if (match && f.size() > longest) found = text, longest = f.size();
  }
  return std::string(found) + (perLeg ? ", leg " + fullName.substr(3, 1) : std::string()) +
         " (docs/mechanisms/rus6.md §4)";
}

sdk::ParameterTable<rus6::Parameters> makeTable() {
  const std::vector<std::string> names = rus6::parameterNames();
  sdk::ParameterTable<rus6::Parameters> table;
  for (const std::string& name : names) {
    if (std::find(names.begin(), names.end(), "leg1." + name) != names.end()) continue;  // alias of six legs' values
    const bool nonNegative = name == "g" || startsWith(name, "eps_");
    table.real(
        name, rus6::parameterUnit(name), describe(name),
        [name](const rus6::Parameters& p) { return rus6::getParameter(p, name); },
        [name](rus6::Parameters& p, double v) { rus6::setParameter(p, name, v); },
        nonNegative ? 0.0 : -std::numeric_limits<double>::infinity());
  }
  return table;
}

}  // namespace

const sdk::ParameterTable<rus6::Parameters>& parameterTable() {
  static const sdk::ParameterTable<rus6::Parameters> table = makeTable();
  return table;
}

const sdk::NamedParameterSets<rus6::Parameters>& parameterSets() {
  static const sdk::NamedParameterSets<rus6::Parameters> sets =
      sdk::NamedParameterSets<rus6::Parameters>()
          .add("default", "the thesis's geometry and masses with physical link and platform inertias (rus6.md §4.6)",
               [] { return rus6::parameterSet("default"); })
          .add("thesis", "the thesis's values verbatim (§4.6); refused by forward dynamics (§7.6)",
               [] { return rus6::parameterSet("thesis"); });
  return sets;
}

}  // namespace mechsim::rus6_plugin
