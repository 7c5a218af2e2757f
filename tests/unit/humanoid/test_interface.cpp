// V35: variable names, units, causality and value references follow spec §5 and §12. The names
// are written out here from the §5 table (not taken from the code), so a renamed or reordered joint
// fails. ZYZ at θ_c = 0 (spec §7): the degenerate branch ψ = 0 with a warning naming the convention.
#include <gtest/gtest.h>

#include <map>

#include "component_driver.hpp"
#include "mechsim/humanoid_plugin/humanoid_mechanism.hpp"
#include "mechsim/humanoid_plugin/ik_component.hpp"
#include "mechsim/humanoid_plugin/inverse_dynamics_component.hpp"
#include "mechsim/humanoid_plugin/plant_component.hpp"

namespace mechsim::humanoid_plugin {
namespace {

const std::vector<std::string>& specJoints() {
  static const std::vector<std::string> j = {
      "left.hip_pitch",       "left.hip_roll",        "left.knee",        "left.ankle_pitch",     "left.ankle_roll",
      "left.ankle_yaw",       "left.toe",             "right.hip_pitch",  "right.hip_roll",       "right.knee",
      "right.ankle_pitch",    "right.ankle_roll",     "right.ankle_yaw",  "right.toe",            "trunk.yaw",
      "trunk.roll",           "left.shoulder_pitch",  "left.shoulder_roll", "left.elbow",         "right.shoulder_pitch",
      "right.shoulder_roll",  "right.elbow"};
  return j;
}

std::map<std::string, VariableInfo> byName(const Component& c) {
  std::map<std::string, VariableInfo> m;
  for (const auto& v : c.info().variables) m[v.name] = v;
  return m;
}

// The group `<joint><suffix>` for all 22 joints: present, given causality and unit, value references
// increasing in ν order; returns [first, last] value reference.
std::pair<ValueRef, ValueRef> checkGroup(const Component& c, const std::string& suffix, Causality causality,
                                         const std::string& unit) {
  const auto vars = byName(c);
  ValueRef first = 0, previous = 0;
  for (std::size_t j = 0; j < specJoints().size(); ++j) {
    const std::string n = specJoints()[j] + suffix;
    const auto it = vars.find(n);
    if (it == vars.end()) {
      ADD_FAILURE() << c.info().kind << ": no variable " << n;
      continue;
    }
    EXPECT_EQ(it->second.causality, causality) << c.info().kind << " " << n;
    EXPECT_EQ(it->second.unit, unit) << c.info().kind << " " << n;
    if (j == 0) first = it->second.valueRef;
    else EXPECT_GT(it->second.valueRef, previous) << c.info().kind << " " << n << " out of ν order";
    previous = it->second.valueRef;
  }
  return {first, previous};
}

TEST(HumanoidInterface, JointVariablesFollowTheSpecTable) {
  IkComponent ik;
  InverseDynamicsComponent id;
  PlantComponent plant;
  // Positions before rates (before accelerations), each group in ν order (§5).
  const auto ikQ = checkGroup(ik, "", Causality::output, "rad"), ikV = checkGroup(ik, ".dot", Causality::output, "rad/s"),
             ikA = checkGroup(ik, ".ddot", Causality::output, "rad/s2");
  EXPECT_LT(ikQ.second, ikV.first);
  EXPECT_LT(ikV.second, ikA.first);
  const auto idQ = checkGroup(id, "", Causality::input, "rad"), idV = checkGroup(id, ".dot", Causality::input, "rad/s"),
             idA = checkGroup(id, ".ddot", Causality::input, "rad/s2");
  EXPECT_LT(idQ.second, idV.first);
  EXPECT_LT(idV.second, idA.first);
  checkGroup(id, ".tau", Causality::output, "N.m");
  checkGroup(plant, ".tau", Causality::input, "N.m");
  const auto plQ = checkGroup(plant, "", Causality::output, "rad"), plV = checkGroup(plant, ".dot", Causality::output, "rad/s");
  EXPECT_LT(plQ.second, plV.first);

  // Plant pelvis state (§5, §12: quaternion and ZYZ, ω and v of point c), outputs with SI units.
  const auto vars = byName(plant);
  const std::map<std::string, std::string> pelvis = {
      {"pelvis.qw", "1"},     {"pelvis.qx", "1"},     {"pelvis.qy", "1"},     {"pelvis.qz", "1"},
      {"pelvis.x", "m"},      {"pelvis.y", "m"},      {"pelvis.z", "m"},      {"pelvis.wx", "rad/s"},
      {"pelvis.wy", "rad/s"}, {"pelvis.wz", "rad/s"}, {"pelvis.vx", "m/s"},   {"pelvis.vy", "m/s"},
      {"pelvis.vz", "m/s"},   {"pelvis.phi", "rad"},  {"pelvis.theta", "rad"}, {"pelvis.psi", "rad"}};
  for (const auto& [name, unit] : pelvis) {
    const auto it = vars.find(name);
    ASSERT_NE(it, vars.end()) << name;
    EXPECT_EQ(it->second.causality, Causality::output) << name;
    EXPECT_EQ(it->second.unit, unit) << name;
  }
  // No feedthrough (§12): the state outputs depend on no input of the step.
  for (const char* n : {"pelvis.qw", "pelvis.theta", "left.knee", "left.knee.dot"})
    for (ValueRef r : vars.at(n).dependsOn) EXPECT_NE(vars.at("left.knee.tau").valueRef, r) << n;
}

TEST(HumanoidInterface, MechanismCoordinatesFollowTheSpecOrder) {
  HumanoidMechanism m;
  const MechanismDescription& d = m.description();
  std::vector<std::string> q = {"pelvis.qw", "pelvis.qx", "pelvis.qy", "pelvis.qz", "pelvis.x", "pelvis.y", "pelvis.z"};
  std::vector<std::string> v = {"pelvis.wx", "pelvis.wy", "pelvis.wz", "pelvis.vx", "pelvis.vy", "pelvis.vz"};
  for (const auto& j : specJoints()) {
    q.push_back(j);
    v.push_back(j);
  }
  ASSERT_EQ(d.positionCoordinates.size(), q.size());
  ASSERT_EQ(d.velocityCoordinates.size(), v.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    EXPECT_EQ(d.positionCoordinates[i].name, q[i]) << i;
    EXPECT_EQ(d.positionCoordinates[i].unit, i < 4 ? "1" : i < 7 ? "m" : "rad") << q[i];
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_EQ(d.velocityCoordinates[i].name, v[i]) << i;
    EXPECT_EQ(d.velocityCoordinates[i].unit, i < 3 || i >= 6 ? "rad/s" : "m/s") << v[i];
  }
}

TEST(HumanoidInterface, ZyzAtThetaZeroIsTheDegenerateBranchWithAWarning) {
  HumanoidMechanism m;
  JointState j;
  j.q = Eigen::VectorXd::Zero(29);
  j.q[0] = 1.0;  // upright pelvis and zero joints: θ_c = 0, the thesis's nominal pose
  j.v = Eigen::VectorXd::Zero(28);
  j.a = Eigen::VectorXd::Zero(28);
  TaskState x;
  const Outcome o = m.forwardKinematics(j, x);
  EXPECT_EQ(o.status, Status::warning);
  EXPECT_NE(o.message.find("pelvis"), std::string::npos) << o.message;
  EXPECT_NE(o.message.find("ZYZ degenerate at theta = 0"), std::string::npos) << o.message;
  ASSERT_EQ(x.position.size(), 26);
  EXPECT_EQ(x.position[4], 0.0);  // θ_c
  EXPECT_EQ(x.position[5], 0.0);  // ψ_c = 0 on the degenerate branch, φ_c carries the yaw
}

}  // namespace
}  // namespace mechsim::humanoid_plugin
