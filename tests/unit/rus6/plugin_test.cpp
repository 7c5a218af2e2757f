// The rus6 plugin layer: component lifecycle and errors, parameters given explicitly, the branch
// change warning (rus6.md §7.7), determinism of save/restore (rus6.md §10 test 23), and every member of the
// Mechanism contract.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "mechsim/rus6/parameters.hpp"
#include "mechsim/value.hpp"
#include "mechsim/rus6_plugin/ik_component.hpp"
#include "mechsim/rus6_plugin/inverse_dynamics_component.hpp"
#include "mechsim/rus6_plugin/plant_component.hpp"
#include "mechsim/rus6_plugin/rus6_mechanism.hpp"
#include "rus6_test_helpers.hpp"

namespace {

using namespace mechsim;
using namespace mechsim::rus6::test;

ValueRef ref(const Component& c, const std::string& name) {
  for (const VariableInfo& v : c.info().variables)
    if (v.name == name) return v.valueRef;
  ADD_FAILURE() << c.info().kind << " has no variable " << name;
  return 0;
}
const Port& port(const Component& c, const std::string& name) {
  for (const Port& p : c.info().ports)
    if (p.name == name) return p;
  ADD_FAILURE() << c.info().kind << " has no port " << name;
  static Port none;
  return none;
}
// By number, whatever the variable's type (parameter_set and assembly_mode are Enumerations).
void set(Component& c, const std::string& name, double value) {
  const VariableInfo& v = c.info().variables.at(ref(c, name));
  ASSERT_EQ(setValue(c, v, fromNumber(v, value)), Status::ok) << c.lastMessage();
}
void setPort(Component& c, const std::string& name, const Eigen::VectorXd& values) {
  const Port& p = port(c, name);
  ASSERT_EQ(static_cast<Eigen::Index>(p.elements.size()), values.size());
  ASSERT_EQ(c.setReal(p.elements.data(), p.elements.size(), values.data()), Status::ok) << c.lastMessage();
}
double get(Component& c, const std::string& name) {
  const VariableInfo& v = c.info().variables.at(ref(c, name));
  Value x;
  EXPECT_EQ(getValue(c, v, x), Status::ok) << c.lastMessage();
  return toNumber(x);
}
bool hasVariable(const Component& c, const std::string& name) {
  for (const VariableInfo& v : c.info().variables)
    if (v.name == name) return true;
  return false;
}
Eigen::VectorXd getPort(Component& c, const std::string& name, Status expected = Status::ok) {
  const Port& p = port(c, name);
  Eigen::VectorXd x(p.elements.size());
  EXPECT_EQ(c.getReal(p.elements.data(), p.elements.size(), x.data()), expected) << c.lastMessage();
  return x;
}

TEST(Rus6Plugin, IkComponentReportsTheTrajectoryJointsAndNamesUnreachableLegs) {
  auto ik = std::make_unique<rus6_plugin::IkComponent>();
  ASSERT_EQ(ik->enterInitialization(0, 0, 10), Status::ok) << ik->lastMessage();
  const auto point = rus6::thesisTrajectory().at(4.5);
  setPort(*ik, "pose", point.position);
  setPort(*ik, "velocity", point.velocity);
  setPort(*ik, "acceleration", point.acceleration);
  ASSERT_EQ(ik->exitInitialization(), Status::ok) << ik->lastMessage();
  const rus6::Model model = makeModel();
  const rus6::IkSolution expected = solveTrajectory(model, 4.5, rus6::AssemblyMode::A);
  EXPECT_EQ(getPort(*ik, "joints"), rus6::jointVector(expected, 0));  // same closed form, same inputs
  EXPECT_EQ(getPort(*ik, "joint_accelerations"), rus6::jointVector(expected, 2));
  // Out of reach: an error status whose message names every leg.
  setPort(*ik, "pose", (rus6::Vector6d() << 0, 0, 0.5, 0, 0, 0).finished());
  getPort(*ik, "joints", Status::error);
  EXPECT_NE(ik->lastMessage().find("leg 6: S_6 out of reach"), std::string::npos) << ik->lastMessage();
  // NaN input: refused.
  const ValueRef x = ref(*ik, "platform.x");
  const double nan = NAN;
  EXPECT_EQ(ik->setReal(&x, 1, &nan), Status::error);
}

TEST(Rus6Plugin, PlantRefusesTheThesisSet) {
  auto plant = std::make_unique<rus6_plugin::PlantComponent>();
  set(*plant, "parameter_set", 1);
  EXPECT_EQ(plant->enterInitialization(0, 0, 1), Status::error);
  EXPECT_NE(plant->lastMessage().find("rus6 forward dynamics refused for parameter set 'thesis': platform inertia "
                                      "I_pp (verbatim from the RUS thesis §3.12) is not positive definite"),
            std::string::npos)
      << plant->lastMessage();
}

// Parameters that differ between the `thesis` and `default` sets (the inertias of rus6.md §4.6), as the
// component names them, each set explicitly to its `default` value (= its start value).
void setDifferingParametersToDefault(Component& c) {
  const rus6::Parameters thesis = rus6::parameterSet("thesis"), defaults = rus6::parameterSet("default");
  int count = 0;
  for (const std::string& name : rus6::parameterNames())
    if (hasVariable(c, name) && rus6::getParameter(thesis, name) != rus6::getParameter(defaults, name)) {
      set(c, name, rus6::getParameter(defaults, name));
      ++count;
    }
  ASSERT_GT(count, 0);
}

TEST(Rus6Plugin, ParameterGivenExplicitlyOverridesTheSetEvenAtItsStartValue) {
  // The plant refuses the thesis set for its platform inertia (PlantRefusesTheThesisSet); with the
  // default set's values given explicitly it is the default model and is accepted.
  auto plant = std::make_unique<rus6_plugin::PlantComponent>();
  set(*plant, "parameter_set", 1);
  setDifferingParametersToDefault(*plant);
  EXPECT_EQ(plant->enterInitialization(0, 0, 1), Status::ok) << plant->lastMessage();
  // Inverse dynamics: thesis set + those values gives the default set's torques bit for bit (the
  // same parameters, the same computation); the thesis set alone differs, so the check can fail.
  auto defaults = std::make_unique<rus6_plugin::InverseDynamicsComponent>(), overridden = std::make_unique<rus6_plugin::InverseDynamicsComponent>(),
       thesis = std::make_unique<rus6_plugin::InverseDynamicsComponent>();
  for (Component* c : {overridden.get(), thesis.get()}) set(*c, "parameter_set", 1);
  setDifferingParametersToDefault(*overridden);
  const auto point = rus6::thesisTrajectory().at(3.0);  // accelerating: the inertias matter
  for (Component* c : {defaults.get(), overridden.get(), thesis.get()}) {
    ASSERT_EQ(c->enterInitialization(0, 0, 10), Status::ok) << c->lastMessage();
    setPort(*c, "pose", point.position);
    setPort(*c, "velocity", point.velocity);
    setPort(*c, "acceleration", point.acceleration);
    ASSERT_EQ(c->exitInitialization(), Status::ok) << c->lastMessage();
  }
  const Eigen::VectorXd expected = getPort(*defaults, "tau");
  EXPECT_EQ(getPort(*overridden, "tau"), expected);
  EXPECT_NE(getPort(*thesis, "tau"), expected);
}

// Gravity off, no torques, the platform thrown up and sideways (1 m/s up, 0.3 m/s along x) from
// home: like a slider-crank, the cranks reach full extension (their dead centres) and carry
// through, so σ_i flips; the sideways part makes the legs reach it at different steps. Each step
// with flips returns a warning naming exactly the legs that flipped (rus6.md §7.7), the work of the step is
// kept, and steps without a flip are ok.
TEST(Rus6Plugin, PlantWarnsNamingTheLegWhoseBranchChanges) {
  auto plant = std::make_unique<rus6_plugin::PlantComponent>();
  set(*plant, "g", 0);
  set(*plant, "start.v.z", 1.0);
  set(*plant, "start.v.x", 0.3);
  ASSERT_EQ(plant->enterInitialization(1e-8, 0, 1), Status::ok) << plant->lastMessage();
  ASSERT_EQ(plant->exitInitialization(), Status::ok) << plant->lastMessage();
  auto branches = [&] {
    rus6::Vector6d s;
    for (int i = 0; i < rus6::kLegs; ++i) s[i] = get(*plant, "leg" + std::to_string(i + 1) + ".branch");
    return s;
  };
  ASSERT_EQ(branches(), (rus6::Vector6d() << 1, -1, 1, -1, 1, -1).finished());  // mode A at t0
  const double energy = get(*plant, "energy"), h = 1e-3;
  std::vector<int> flips(rus6::kLegs, 0);
  int warningSteps = 0;
  for (int k = 0; k < 250; ++k) {
    const rus6::Vector6d before = branches();
    const Status status = plant->doStep(k * h, h);
    const std::string message = plant->lastMessage();  // before getReal clears it
    const rus6::Vector6d after = branches();
    ASSERT_EQ(status, before == after ? Status::ok : Status::warning) << "step " << k << ": " << message;
    warningSteps += status == Status::warning;
    for (int i = 0; i < rus6::kLegs; ++i) {
      const std::string named = "leg " + std::to_string(i + 1) + ": branch sigma changed from " +
                                (before[i] > 0 ? "+1 to -1" : "-1 to +1");
      const bool flipped = before[i] != after[i];
      EXPECT_EQ(message.find(named) != std::string::npos, flipped) << "step " << k << ": " << message;
      flips[i] += flipped;
    }
  }
  // The legs pass their dead centres at different steps, some not at all within 0.25 s, so the
  // check above tells named legs from unnamed ones.
  EXPECT_GE(warningSteps, 2);
  EXPECT_NE(std::count(flips.begin(), flips.end(), 0), 0);
  EXPECT_LE(*std::max_element(flips.begin(), flips.end()), 1);
  // The passage is physical, not a numerical jump: energy kept (rtol 1e-8; the BDF drift over
  // 0.25 s is below 1e-6 relative), constraints kept.
  EXPECT_NEAR(get(*plant, "energy"), energy, 1e-5 * energy);
  EXPECT_LT(get(*plant, "constraint_residual"), 1e-7);
}

TEST(Rus6Plugin, InverseDynamicsFormulationsAgreeAndThesisAxisNeedsTheThesisSystem) {
  auto production = std::make_unique<rus6_plugin::InverseDynamicsComponent>(), thesis = std::make_unique<rus6_plugin::InverseDynamicsComponent>();
  set(*thesis, "formulation", 1);
  const auto point = rus6::thesisTrajectory().at(6.0);
  for (Component* c : {production.get(), thesis.get()}) {
    ASSERT_EQ(c->enterInitialization(0, 0, 10), Status::ok) << c->lastMessage();
    setPort(*c, "pose", point.position);
    setPort(*c, "velocity", point.velocity);
    setPort(*c, "acceleration", point.acceleration);
    set(*c, "tool.f_t", 3.0);
    ASSERT_EQ(c->exitInitialization(), Status::ok) << c->lastMessage();
  }
  const Eigen::VectorXd a = getPort(*production, "tau"), b = getPort(*thesis, "tau");
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-9 * b.cwiseAbs().maxCoeff());  // rus6.md §6.3 step 7
  auto wrong = std::make_unique<rus6_plugin::InverseDynamicsComponent>();
  set(*wrong, "u_moment_axis", 1);
  EXPECT_EQ(wrong->enterInitialization(0, 0, 1), Status::error);
}

// Plant holding the static torques at home: run, save, continue; restore, re-run: bit-identical.
TEST(Rus6Plugin, PlantSaveRestoreRerunIsBitIdentical) {
  auto plant = std::make_unique<rus6_plugin::PlantComponent>();
  ASSERT_EQ(plant->enterInitialization(1e-8, 0, 1), Status::ok) << plant->lastMessage();
  const rus6::Model model = makeModel();
  rus6::DynamicsResult statics;
  rus6::inverseDynamics(model, solveHome(model, rus6::AssemblyMode::A), {}, statics);
  setPort(*plant, "tau", statics.tau);
  ASSERT_EQ(plant->exitInitialization(), Status::ok) << plant->lastMessage();
  const double h = 1e-3;
  auto run = [&](int from, int to) {
    std::vector<Eigen::VectorXd> rows;
    for (int k = from; k < to; ++k) {
      // A slowly varying input, so that the held torque changes at every communication point.
      setPort(*plant, "tau", statics.tau + rus6::Vector6d::Constant(0.01 * std::sin(20.0 * k * h)));
      EXPECT_EQ(plant->doStep(k * h, h), Status::ok) << plant->lastMessage();
      Eigen::VectorXd row(42);
      row << getPort(*plant, "pose"), getPort(*plant, "joints");
      rows.push_back(row);
    }
    return rows;
  };
  run(0, 20);
  ComponentState saved;
  ASSERT_EQ(plant->saveState(saved), Status::ok);
  const auto first = run(20, 60);
  ASSERT_EQ(plant->restoreState(saved), Status::ok) << plant->lastMessage();
  const auto second = run(20, 60);
  for (std::size_t k = 0; k < first.size(); ++k) EXPECT_EQ(first[k], second[k]) << "row " << k;
  EXPECT_NE(first.front(), first.back());  // the platform did move
}

TEST(Rus6Plugin, MechanismContract) {
  auto mechanism = std::make_unique<rus6_plugin::Rus6Mechanism>();
  const MechanismDescription& d = mechanism->description();
  EXPECT_EQ(d.positionCoordinates.size(), 36u);
  EXPECT_EQ(d.efforts.size(), 6u);
  EXPECT_EQ(d.parameterSets, (std::vector<std::string>{"default", "thesis"}));
  const rus6::Model model = makeModel();
  // IK ↔ FK.
  const auto point = rus6::thesisTrajectory().at(4.5);
  JointState joints;
  ASSERT_TRUE(mechanism->inverseKinematics({point.position, point.velocity, point.acceleration}, {}, joints));
  TaskState task;
  ASSERT_TRUE(mechanism->forwardKinematics(joints, task));
  EXPECT_LT((task.position - point.position).cwiseAbs().maxCoeff(), 1e-12);  // closed-form round trip
  EXPECT_LT((task.acceleration - point.acceleration).cwiseAbs().maxCoeff(), 1e-12);
  // Inverse dynamics equals the model's; forward dynamics under those torques returns the IK accelerations.
  Efforts efforts;
  ASSERT_TRUE(mechanism->inverseDynamics(joints, Eigen::Vector2d(0, 0), efforts));
  EXPECT_LT((efforts.actuated - trajectoryTorques(model, 4.5, rus6::AssemblyMode::A)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(efforts.reactionNames.size(), 90u);
  Eigen::VectorXd a;
  ASSERT_TRUE(mechanism->forwardDynamics(joints, efforts.actuated, Eigen::VectorXd(), a));
  EXPECT_LT((a - joints.a).cwiseAbs().maxCoeff(), 1e-8 * joints.a.cwiseAbs().maxCoeff());  // saddle-point solve
  double e = 0;
  ASSERT_TRUE(mechanism->energy(joints, e));
  EXPECT_NEAR(e, rus6::mechanismEnergy(model, solveTrajectory(model, 4.5, rus6::AssemblyMode::A)).total(), 1e-12);
  // The DAE: consistent values have a residual ≤ 1e-10 (rus6.md §7.5).
  const DaeModel* dae = mechanism->dae();
  ASSERT_NE(dae, nullptr);
  Eigen::VectorXd y, yp, r;
  ASSERT_TRUE(dae->consistentInitialValues(joints, efforts.actuated, y, yp));
  ASSERT_TRUE(dae->residual(0, y, yp, efforts.actuated, r));
  EXPECT_LE(r.cwiseAbs().maxCoeff(), 1e-10);
  JointState back;
  ASSERT_TRUE(dae->jointState(y, yp, back));
  EXPECT_LT((back.q - joints.q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(dae->constraintResidual(y), 1e-12);
  // Samples: the last rejectedSamples() are refused by IK, the others accepted.
  const auto samples = mechanism->samples();
  ASSERT_GE(mechanism->rejectedSamples(), 1);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const bool rejected = k + mechanism->rejectedSamples() >= samples.size();
    const Outcome o = mechanism->inverseKinematics(samples[k], {}, joints);
    EXPECT_EQ(static_cast<bool>(o), !rejected) << k << ": " << o.message;
  }
  // The thesis set: accepted for IK/ID, refused for the DAE; unknown parameters are errors.
  ASSERT_TRUE(mechanism->useParameterSet("thesis"));
  EXPECT_EQ(mechanism->dae(), nullptr);
  EXPECT_FALSE(mechanism->setParameter("no_such_parameter", 1.0));
  EXPECT_FALSE(mechanism->useParameterSet("nonsense"));
  // A joint state off the loop closure is refused, naming the leg.
  ASSERT_TRUE(mechanism->useParameterSet("default"));
  ASSERT_TRUE(mechanism->inverseKinematics({point.position, point.velocity, point.acceleration}, {}, joints));
  joints.q[6 * 3 + 1] += 1e-3;  // θ7 of leg 4
  const Outcome bad = mechanism->inverseDynamics(joints, Eigen::VectorXd(), efforts);
  EXPECT_FALSE(bad);
  EXPECT_NE(bad.message.find("leg 4"), std::string::npos) << bad.message;
}

}  // namespace
