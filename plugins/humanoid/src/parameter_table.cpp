#include "mechsim/humanoid_plugin/parameter_table.hpp"

#include <limits>
#include <string>

namespace mechsim::humanoid_plugin {

namespace {

using humanoid::HumanoidParameters;
using Getter = double (*)(const HumanoidParameters&);
constexpr double kAny = -std::numeric_limits<double>::infinity();

sdk::ParameterTable<HumanoidParameters> makeTable() {
  sdk::ParameterTable<HumanoidParameters> table;
  auto setter = [](std::string key) { return [key](HumanoidParameters& p, double v) { p.set(key, v); }; };
  auto real = [&](const char* key, const char* unit, const char* description, Getter get, double min = kAny) {
    table.real(key, unit, description, get, setter(key), min);
  };
  auto choice = [&](const char* key, const char* description, std::vector<EnumerationItem> items, Getter get) {
    table.enumeration(key, description, std::move(items), get, setter(key));
  };
  real("mass.total", "kg", "total mass; scales every mass and inertia (humanoid.md §6.6)", [](const HumanoidParameters& p) {
    double m = 0.0;
    for (const auto& b : p.bodies) m += b.mass;
    return m;
  });
  real("gravity", "m/s2", "gravity along -z", [](const HumanoidParameters& p) { return p.gravity; }, 0.0);
  real("geom.y21", "m", "c -> hip-pitch axis, lateral", [](const HumanoidParameters& p) { return p.y21; });
  real("geom.y43", "m", "hip link, lateral", [](const HumanoidParameters& p) { return p.y43; });
  real("geom.z65", "m", "thigh H -> K", [](const HumanoidParameters& p) { return p.z65; });
  real("geom.z87", "m", "shank K -> A", [](const HumanoidParameters& p) { return p.z87; });
  real("geom.z1110", "m", "A -> foot frame along the ankle-yaw axis", [](const HumanoidParameters& p) { return p.z1110; });
  real("geom.z1312", "m", "foot frame -> toe-joint level", [](const HumanoidParameters& p) { return p.z1312; });
  real("geom.x1413", "m", "foot: forward to the toe joint", [](const HumanoidParameters& p) { return p.x1413; });
  real("geom.xgp", "m", "toe joint -> toe CoM", [](const HumanoidParameters& p) { return p.xgp; });
  real("geom.z10", "m", "c -> pelvis CoM, vertical", [](const HumanoidParameters& p) { return p.z10; });
  real("thesis.force", "N", "thesis mode: vertical force on each stance foot",
       [](const HumanoidParameters& p) { return p.thesisForce; });
  real("physical.ds_length", "m", "double support: moment weight length", [](const HumanoidParameters& p) { return p.dsLength; });
  real("sole.heel", "m", "sole rectangle: heel behind the sole point S", [](const HumanoidParameters& p) { return p.soleHeel; });
  real("sole.toe", "m", "sole rectangle: toe tip ahead of S", [](const HumanoidParameters& p) { return p.soleToe; });
  real("sole.half_width", "m", "sole rectangle: half width", [](const HumanoidParameters& p) { return p.soleHalfWidth; });
  real("contact.friction", "1", "friction coefficient for the weld-validity flag",
       [](const HumanoidParameters& p) { return p.friction; }, 0.0);
  choice("ik.foot_point", "IK foot point", {{"ankle", 0, "ankle centre A"}, {"toe_cg", 1, "toe CoM (thesis R_p)"}},
         [](const HumanoidParameters& p) { return p.ikFootPoint == humanoid::FootPoint::ankle ? 0.0 : 1.0; });
  real("ik.singular_tol", "1", "singularity threshold of the leg IK", [](const HumanoidParameters& p) { return p.ikSingularTol; },
       0.0);
  choice("id.mode", "inverse dynamics mode (humanoid.md §10); the sets differ only in it (§6.5)",
         {{"physical", 0, "physical mode (§10.4)"}, {"thesis", 1, "thesis mode (§10.3)"}},
         [](const HumanoidParameters& p) { return p.idMode == humanoid::IdMode::thesis ? 1.0 : 0.0; });
  choice("id.tdot", "Tdot of the NOC", {{"correct", 0, "correct Tdot"}, {"thesis", 1, "the thesis's Tdot (E13; test V18 only)"}},
         [](const HumanoidParameters& p) { return p.thesisTdot ? 1.0 : 0.0; });
  return table;
}

}  // namespace

const sdk::ParameterTable<HumanoidParameters>& parameterTable() {
  static const sdk::ParameterTable<HumanoidParameters> table = makeTable();
  return table;
}

const sdk::NamedParameterSets<HumanoidParameters>& parameterSets() {
  static const sdk::NamedParameterSets<HumanoidParameters> sets =
      sdk::NamedParameterSets<HumanoidParameters>()
          .add("default", "physical mode (humanoid.md §6.5)", [] { return HumanoidParameters::defaults(); })
          .add("thesis", "thesis mode (humanoid.md §6.5)", [] { return HumanoidParameters::thesisSet(); });
  return sets;
}

}  // namespace mechsim::humanoid_plugin
