#include "mechsim/humanoid_plugin/humanoid_component.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "mechsim/core/error.hpp"

namespace mechsim::humanoid_plugin {

namespace {

using humanoid::HumanoidParameters;

// A scalar model key exposed as a component parameter; `get` reads its value from a parameter set. A
// key with items is an Enumeration whose item values are the numbers HumanoidParameters::set takes.
struct KeySpec {
  const char* name;
  const char* unit;
  const char* description;
  double (*get)(const HumanoidParameters&);
  std::vector<EnumerationItem> items = {};
};

// id.mode defaults to this item: "as the parameter set" (the sets differ only in id.mode, humanoid.md §6.5).
constexpr double kFromSet = -1.0;

const KeySpec kKeys[] = {
    {"gravity", "m/s2", "gravity along -z", [](const HumanoidParameters& p) { return p.gravity; }},
    {"mass.total", "kg", "total mass; scales every mass and inertia (humanoid.md §6.6)",
     [](const HumanoidParameters& p) {
       double m = 0.0;
       for (const auto& b : p.bodies) m += b.mass;
       return m;
     }},
    {"geom.y21", "m", "c -> hip-pitch axis, lateral", [](const HumanoidParameters& p) { return p.y21; }},
    {"geom.y43", "m", "hip link, lateral", [](const HumanoidParameters& p) { return p.y43; }},
    {"geom.z65", "m", "thigh H -> K", [](const HumanoidParameters& p) { return p.z65; }},
    {"geom.z87", "m", "shank K -> A", [](const HumanoidParameters& p) { return p.z87; }},
    {"geom.z1110", "m", "A -> foot frame along the ankle-yaw axis", [](const HumanoidParameters& p) { return p.z1110; }},
    {"geom.z1312", "m", "foot frame -> toe-joint level", [](const HumanoidParameters& p) { return p.z1312; }},
    {"geom.x1413", "m", "foot: forward to the toe joint", [](const HumanoidParameters& p) { return p.x1413; }},
    {"geom.xgp", "m", "toe joint -> toe CoM", [](const HumanoidParameters& p) { return p.xgp; }},
    {"geom.z10", "m", "c -> pelvis CoM, vertical", [](const HumanoidParameters& p) { return p.z10; }},
    {"thesis.force", "N", "thesis mode: vertical force on each stance foot", [](const HumanoidParameters& p) { return p.thesisForce; }},
    {"physical.ds_length", "m", "double support: moment weight length", [](const HumanoidParameters& p) { return p.dsLength; }},
    {"sole.heel", "m", "sole rectangle: heel behind the sole point S", [](const HumanoidParameters& p) { return p.soleHeel; }},
    {"sole.toe", "m", "sole rectangle: toe tip ahead of S", [](const HumanoidParameters& p) { return p.soleToe; }},
    {"sole.half_width", "m", "sole rectangle: half width", [](const HumanoidParameters& p) { return p.soleHalfWidth; }},
    {"contact.friction", "1", "friction coefficient for the weld-validity flag", [](const HumanoidParameters& p) { return p.friction; }},
    {"ik.foot_point", "", "IK foot point",
     [](const HumanoidParameters& p) { return p.ikFootPoint == humanoid::FootPoint::ankle ? 0.0 : 1.0; },
     {{"ankle", 0, "ankle centre A"}, {"toe_cg", 1, "toe CoM (thesis R_p)"}}},
    {"ik.singular_tol", "1", "singularity threshold of the leg IK", [](const HumanoidParameters& p) { return p.ikSingularTol; }},
    {"id.mode", "", "inverse dynamics mode (humanoid.md §10)", [](const HumanoidParameters&) { return kFromSet; },
     {{"from_set", -1, "as the parameter set"}, {"physical", 0, "physical mode (§10.4)"}, {"thesis", 1, "thesis mode (§10.3)"}}},
    {"id.tdot", "", "Tdot of the NOC", [](const HumanoidParameters& p) { return p.thesisTdot ? 1.0 : 0.0; },
     {{"correct", 0, "correct Tdot"}, {"thesis", 1, "the thesis's Tdot (E13; test V18 only)"}}},
};

}  // namespace

const std::vector<std::string>& parameterSetNames() {
  static const std::vector<std::string> names = {"default", "thesis"};
  return names;
}

HumanoidParameters parameterSet(int index) {
  if (index == 0) return HumanoidParameters::defaults();
  if (index == 1) return HumanoidParameters::thesisSet();
  throw core::InvalidInputError("parameter 'parameter_set' must be 0 (default) or 1 (thesis), got " +
                                std::to_string(index));
}

humanoid::FrameMotion toMotion(const FrameVariables& f, const std::string& what) {
  const Eigen::Quaterniond q(f.pose[0], f.pose[1], f.pose[2], f.pose[3]);
  if (!(q.norm() > 1e-6)) throw core::InvalidInputError(what + ": orientation quaternion has norm " + std::to_string(q.norm()));
  humanoid::FrameMotion m;
  m.Q = q.normalized().toRotationMatrix();
  m.position << f.pose[4], f.pose[5], f.pose[6];
  m.omega << f.twist[0], f.twist[1], f.twist[2];
  m.velocity << f.twist[3], f.twist[4], f.twist[5];
  m.alpha << f.twistRate[0], f.twistRate[1], f.twistRate[2];
  m.acceleration << f.twistRate[3], f.twistRate[4], f.twistRate[5];
  return m;
}

void fromMotion(const humanoid::FrameMotion& m, FrameVariables& f) {
  Eigen::Quaterniond q(m.Q);
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  f.pose = {q.w(), q.x(), q.y(), q.z(), m.position.x(), m.position.y(), m.position.z()};
  f.twist = {m.omega.x(), m.omega.y(), m.omega.z(), m.velocity.x(), m.velocity.y(), m.velocity.z()};
  f.twistRate = {m.alpha.x(), m.alpha.y(), m.alpha.z(), m.acceleration.x(), m.acceleration.y(), m.acceleration.z()};
}

void ContactMonitors::set(const Eigen::Vector3d& zmpPoint, bool normal, bool inside, bool friction, double margin) {
  for (int i = 0; i < 3; ++i) zmp[static_cast<std::size_t>(i)] = zmpPoint[i];
  normalPositive = normal;
  copInsideSole = inside;
  withinFriction = friction;
  holds = normal && inside && friction;
  soleMargin = std::isfinite(margin) ? margin : 0.0;
}

void HumanoidComponent::declareModelParameters() {
  asEnumeration(addParameter("parameter_set", &parameterSet_,
                             "named parameter set: default (physical mode), thesis (thesis mode)"),
                itemsNamed(parameterSetNames()));
  const HumanoidParameters defaults = HumanoidParameters::defaults();
  keys_.reserve(std::size(kKeys));
  for (const KeySpec& k : kKeys) keys_.push_back({k.name, k.get(defaults), static_cast<std::int64_t>(k.get(defaults))});
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    const KeySpec& k = kKeys[i];
    if (k.items.empty()) keys_[i].ref = addParameter(k.name, &keys_[i].value, k.unit, k.description);
    else keys_[i].ref = asEnumeration(addParameter(k.name, &keys_[i].item, k.description), k.items);
  }
}

HumanoidParameters HumanoidComponent::modelParameters() const {
  // A key the user set overrides the chosen set, whatever its value (from_set asks for the set's);
  // mass.total first, so that explicit keys win over its scaling (humanoid.md §6.6).
  HumanoidParameters p = parameterSet(static_cast<int>(parameterSet_));
  auto value = [&](std::size_t i) { return kKeys[i].items.empty() ? keys_[i].value : static_cast<double>(keys_[i].item); };
  auto overrides = [&](std::size_t i) { return isExplicitlySet(keys_[i].ref) && value(i) != kFromSet; };
  for (std::size_t i = 0; i < keys_.size(); ++i)
    if (keys_[i].name == "mass.total" && overrides(i)) p.set(keys_[i].name, value(i));
  for (std::size_t i = 0; i < keys_.size(); ++i)
    if (keys_[i].name != "mass.total" && overrides(i)) p.set(keys_[i].name, value(i));
  return p;
}

std::vector<ValueRef> HumanoidComponent::declareFrame(const std::string& prefix, const std::string& port,
                                                      Causality causality, FrameVariables& f, const std::string& what,
                                                      const std::vector<ValueRef>& dependsOn, bool withAcceleration) {
  auto add = [&](const std::string& name, double* storage, const char* unit, const std::string& description) {
    return causality == Causality::input
               ? addInput(prefix + "." + name, storage, unit, what + ": " + description)
               : addOutput(prefix + "." + name, storage, unit, what + ": " + description, sdk::dependsOn(dependsOn));
  };
  static const char* poseNames[] = {"qw", "qx", "qy", "qz", "x", "y", "z"};
  static const char* twistNames[] = {"wx", "wy", "wz", "vx", "vy", "vz"};
  std::vector<ValueRef> pose, twist, rate;
  for (int i = 0; i < 7; ++i)
    pose.push_back(add(poseNames[i], &f.pose[static_cast<std::size_t>(i)], i < 4 ? "1" : "m",
                       i < 4 ? "orientation quaternion (scalar first, world)" : "position (world)"));
  for (int i = 0; i < 6; ++i)
    twist.push_back(add(twistNames[i], &f.twist[static_cast<std::size_t>(i)], i < 3 ? "rad/s" : "m/s",
                        i < 3 ? "angular velocity (world)" : "velocity of the point (world)"));
  for (int i = 0; i < (withAcceleration ? 6 : 0); ++i)
    rate.push_back(add(std::string(twistNames[i]) + ".dot", &f.twistRate[static_cast<std::size_t>(i)],
                       i < 3 ? "rad/s2" : "m/s2", i < 3 ? "angular acceleration (world)" : "acceleration of the point (world)"));
  addPort(port, causality, pose);
  addPort(port + "_rate", causality, twist);
  if (withAcceleration) addPort(port + "_acc", causality, rate);
  std::vector<ValueRef> all = pose;
  all.insert(all.end(), twist.begin(), twist.end());
  all.insert(all.end(), rate.begin(), rate.end());
  return all;
}

void HumanoidComponent::declareContactMonitors(ContactMonitors& m, const std::string& zmpDescription,
                                               const std::string& normalDescription,
                                               const std::vector<ValueRef>& dependsOn) {
  addPort("zmp", Causality::output,
          {addOutput("zmp.x", &m.zmp[0], "m", zmpDescription, sdk::dependsOn(dependsOn)),
           addOutput("zmp.y", &m.zmp[1], "m", zmpDescription, sdk::dependsOn(dependsOn)),
           addOutput("zmp.z", &m.zmp[2], "m", zmpDescription, sdk::dependsOn(dependsOn))});
  addOutput("weld.normal_positive", &m.normalPositive, normalDescription, sdk::dependsOn(dependsOn));
  addOutput("weld.cop_inside_sole", &m.copInsideSole, "true if the ZMP lies inside the sole rectangle",
            sdk::dependsOn(dependsOn));
  addOutput("weld.sole_margin", &m.soleMargin, "m",
            "distance of the ZMP (the stance foot's centre of pressure) from the sole's nearest edge: negative "
            "outside, 0 without a normal force or a stance foot; in double support the smaller of the two feet's",
            sdk::dependsOn(dependsOn));
  addOutput("weld.within_friction", &m.withinFriction, "true if |f_t| <= contact.friction f_n",
            sdk::dependsOn(dependsOn));
  addOutput("weld.holds", &m.holds, "true if all three hold: the weld would hold in reality",
            sdk::dependsOn(dependsOn));
}

}  // namespace mechsim::humanoid_plugin
