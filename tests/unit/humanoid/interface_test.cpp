// V35: variable names, units, causality and value references follow humanoid.md §5 and §12. The names
// are written out here from the humanoid.md §5 table (not taken from the code), so a renamed or reordered
// joint fails. ZYZ at θ_c = 0 (humanoid.md §7): the degenerate branch ψ = 0 with a warning naming the
// convention, and the plant's ZYZ rates NaN with a warning; away from it they are E⁻¹ω.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "component_driver.hpp"
#include "mechsim/core/rotations.hpp"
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
  // Positions before rates (before accelerations), each group in ν order (humanoid.md §5).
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

  // Plant pelvis state (humanoid.md §5, §12: quaternion and ZYZ, ω and v of point c), outputs with SI units.
  const auto vars = byName(plant);
  const std::map<std::string, std::string> pelvis = {
      {"pelvis.qw", "1"},     {"pelvis.qx", "1"},     {"pelvis.qy", "1"},     {"pelvis.qz", "1"},
      {"pelvis.x", "m"},      {"pelvis.y", "m"},      {"pelvis.z", "m"},      {"pelvis.wx", "rad/s"},
      {"pelvis.wy", "rad/s"}, {"pelvis.wz", "rad/s"}, {"pelvis.vx", "m/s"},   {"pelvis.vy", "m/s"},
      {"pelvis.vz", "m/s"},   {"pelvis.phi", "rad"},  {"pelvis.theta", "rad"}, {"pelvis.psi", "rad"},
      {"pelvis.phi.dot", "rad/s"}, {"pelvis.theta.dot", "rad/s"}, {"pelvis.psi.dot", "rad/s"}};
  for (const auto& [name, unit] : pelvis) {
    const auto it = vars.find(name);
    ASSERT_NE(it, vars.end()) << name;
    EXPECT_EQ(it->second.causality, Causality::output) << name;
    EXPECT_EQ(it->second.unit, unit) << name;
  }
  // No feedthrough (humanoid.md §12): the state outputs depend on no input of the step.
  for (const char* n : {"pelvis.qw", "pelvis.theta", "left.knee", "left.knee.dot", "pelvis.theta.dot"})
    for (ValueRef r : vars.at(n).dependsOn) EXPECT_NE(vars.at("left.knee.tau").valueRef, r) << n;
  // Each version appends (humanoid.md §5: value references never change between versions): 1.1 the ZYZ rates
  // in φ, θ, ψ order, 1.2 fd.jacobian_reuse and the nine solver.* counters after them.
  const auto count = static_cast<ValueRef>(plant.info().variables.size());
  EXPECT_EQ(vars.at("pelvis.phi.dot").valueRef, count - 13);
  EXPECT_EQ(vars.at("pelvis.theta.dot").valueRef, count - 12);
  EXPECT_EQ(vars.at("pelvis.psi.dot").valueRef, count - 11);
  EXPECT_EQ(vars.at("fd.jacobian_reuse").valueRef, count - 10);
  EXPECT_EQ(vars.at("solver.steps").valueRef, count - 9);
  EXPECT_EQ(vars.at("solver.reinitializations").valueRef, count - 1);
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

// The plant in flight (no weld, so any pelvis attitude is a consistent start) from init.pelvis with
// quaternion `q` and angular velocity `omega`, all joints at zero.
void startPlantInFlight(PlantComponent& plant, const Eigen::Quaterniond& q, const Eigen::Vector3d& omega) {
  ASSERT_EQ(test::set(plant, "contact.mode", 1), Status::ok);
  ASSERT_EQ(plant.enterInitialization(1e-8, 0.0, 1.0), Status::ok) << plant.lastMessage();
  const double pose[] = {q.w(), q.x(), q.y(), q.z(), 0.0, 0.0, 1.0};
  const char* poseNames[] = {"qw", "qx", "qy", "qz", "x", "y", "z"};
  for (int i = 0; i < 7; ++i) ASSERT_EQ(test::set(plant, std::string("init.pelvis.") + poseNames[i], pose[i]), Status::ok);
  const char* omegaNames[] = {"wx", "wy", "wz"};
  for (int i = 0; i < 3; ++i) ASSERT_EQ(test::set(plant, std::string("init.pelvis.") + omegaNames[i], omega[i]), Status::ok);
}

Eigen::Vector3d plantVector(PlantComponent& plant, const std::string& a, const std::string& b, const std::string& c) {
  return {test::get(plant, a), test::get(plant, b), test::get(plant, c)};
}

TEST(HumanoidInterface, PlantZyzRatesAreNanAndWarnWhenReadAtThetaZero) {
  // The thesis's nominal pose, upright pelvis (θ_c = 0), turning about the vertical only. That state
  // is expected: no warning, until the NaN ZYZ rates are read (humanoid.md §7), then one, once.
  PlantComponent plant;
  startPlantInFlight(plant, Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 0.2));
  ASSERT_EQ(plant.exitInitialization(), Status::ok) << plant.lastMessage();
  double rate = 0.0;
  const ValueRef phiDot = test::ref(plant, "pelvis.phi.dot");
  ASSERT_EQ(plant.getReal(&phiDot, 1, &rate), Status::warning);
  const std::string m = plant.lastMessage();
  for (const char* part : {"humanoid.plant", "pelvis", "ZYZ rates singular at theta_c = 0", "zyz.singular_tol",
                           "pelvis.phi.dot", "NaN", "quaternion and omega outputs stay valid"})
    EXPECT_NE(m.find(part), std::string::npos) << "'" << part << "' missing in: " << m;
  for (const char* n : {"pelvis.phi.dot", "pelvis.theta.dot", "pelvis.psi.dot"}) EXPECT_TRUE(std::isnan(test::get(plant, n))) << n;
  EXPECT_EQ(test::get(plant, "pelvis.psi"), 0.0);  // the degenerate branch
  // Quaternion and ω stay valid: exactly the initial state (nothing projected in flight at rest).
  EXPECT_EQ(test::get(plant, "pelvis.qw"), 1.0);
  EXPECT_EQ(test::get(plant, "pelvis.wz"), 0.2);
  // Spinning about the vertical keeps θ_c = 0 (up to round-off, far below zyz.singular_tol): the
  // plant stays singular and the warning is not repeated, for any of the three rates.
  for (int k = 0; k < 5; ++k) {
    ASSERT_EQ(plant.doStep(k * 1e-3, 1e-3), Status::ok) << plant.lastMessage();
    const ValueRef thetaDot = test::ref(plant, "pelvis.theta.dot");
    EXPECT_EQ(plant.getReal(&thetaDot, 1, &rate), Status::ok) << k << ": " << plant.lastMessage();
    EXPECT_TRUE(std::isnan(rate)) << k;
  }
}

TEST(HumanoidInterface, PlantZyzRatesAwayFromTheSingularityAreTheInverseOfE) {
  // A tilted pelvis (θ_c = 0.7, |sin θ_c| = 0.64 >> zyz.singular_tol) with a general ω. The reference
  // solves E(φ, θ) ż = ω with Eigen's LU on core::zyzRateMatrix, independent of the closed-form E⁻¹
  // the plant uses. Tolerance 1e-12 rad/s: cond(E) ~ 1/sin θ_c ~ 2 and |ω| < 1, so the two
  // solutions differ by a few 1e-16.
  PlantComponent plant;
  const Eigen::Vector3d zyz(0.4, 0.7, -0.3);
  startPlantInFlight(plant, core::zyzToQuaternion(zyz), Eigen::Vector3d(0.3, -0.2, 0.5));
  ASSERT_EQ(plant.exitInitialization(), Status::ok) << plant.lastMessage();
  auto check = [&](const std::string& when) {
    const Eigen::Vector3d angles = plantVector(plant, "pelvis.phi", "pelvis.theta", "pelvis.psi");
    const Eigen::Vector3d omega = plantVector(plant, "pelvis.wx", "pelvis.wy", "pelvis.wz");
    const Eigen::Vector3d rates = plantVector(plant, "pelvis.phi.dot", "pelvis.theta.dot", "pelvis.psi.dot");
    const Eigen::Vector3d expected = core::zyzRateMatrix(angles).partialPivLu().solve(omega);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(rates[i], expected[i], 1e-12) << when << " component " << i;
    return angles;
  };
  // At t0 the outputs are the initial state itself (same tolerance: quaternion -> matrix -> ZYZ).
  EXPECT_LT((check("t0") - zyz).norm(), 1e-12);
  for (int k = 0; k < 20; ++k) ASSERT_EQ(plant.doStep(k * 1e-3, 1e-3), Status::ok) << plant.lastMessage();
  check("t = 0.02 s");
}

}  // namespace
}  // namespace mechsim::humanoid_plugin
