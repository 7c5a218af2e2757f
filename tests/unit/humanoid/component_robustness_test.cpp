// The humanoid components on the edges the conformance kit probes: parameter ranges of the gait,
// independence of instances (with the same communication points), the ZMP without a normal force,
// a plant started from an inconsistent state, the plant's weld force at t0, and save/restore of
// the plant across a support exchange (V39).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "component_driver.hpp"
#include "mechsim/core/error.hpp"
#include "mechsim/humanoid/gait.hpp"
#include "mechsim/humanoid_plugin/gait_component.hpp"
#include "mechsim/humanoid_plugin/ik_component.hpp"
#include "mechsim/humanoid_plugin/inverse_dynamics_component.hpp"
#include "mechsim/humanoid_plugin/joint_variables.hpp"
#include "mechsim/humanoid_plugin/plant_component.hpp"

namespace mechsim::humanoid_plugin {
namespace {

using test::get;
using test::set;

std::vector<ValueRef> outputs(const Component& c) {
  std::vector<ValueRef> refs;
  for (const auto& v : c.info().variables)
    if (v.causality == Causality::output) refs.push_back(v.valueRef);
  return refs;
}

// Every output as a number (the Boolean weld flags as 0/1).
std::vector<double> read(Component& c) {
  std::vector<double> x;
  for (ValueRef r : outputs(c)) {
    Value value;
    EXPECT_EQ(getValue(c, c.info().variables[r], value), Status::ok) << c.lastMessage();
    x.push_back(toNumber(value));
  }
  return x;
}

// "" if the output rows are bit-identical, else the first output that differs.
std::string firstDifference(const Component& c, const std::vector<double>& a, const std::vector<double>& b) {
  const auto refs = outputs(c);
  if (a.size() != refs.size() || b.size() != refs.size()) return "row size";
  for (std::size_t i = 0; i < refs.size(); ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0) return c.info().variables[refs[i]].name;
  return {};
}

// Sets every input `<prefix><name>` of `to` from the output `<name>` of `from`.
// Reading `from` must give ok, or also a warning if `mayWarn` (a component warns once, at the
// evaluation that has something to report, not again on each later read of the same outputs).
void wire(Component& from, Component& to, const std::string& prefix = "", bool mayWarn = false) {
  for (const auto& v : to.info().variables) {
    if (v.causality != Causality::input || v.name.rfind(prefix, 0) != 0) continue;
    const std::string name = v.name.substr(prefix.size());
    for (const auto& w : from.info().variables)
      if (w.causality == Causality::output && w.name == name) {
        Value x;  // of the output's type (the stance flags are Booleans)
        const Status s = getValue(from, w, x);
        EXPECT_TRUE(s == Status::ok || (mayWarn && s == Status::warning)) << from.lastMessage();
        ASSERT_EQ(setValue(to, v, x), Status::ok) << to.lastMessage();
      }
  }
}

bool isZyzRate(const std::string& name) { return name == "pelvis.phi.dot" || name == "pelvis.theta.dot" || name == "pelvis.psi.dot"; }

// Gait, IK and inverse dynamics at t (from t0 = t), and a plant started there from their state
// with their torques, unless `plantParameters` refuse.
struct Rig {
  GaitComponent gait;
  IkComponent ik;
  InverseDynamicsComponent id;
  PlantComponent plant;
  Status idStatus = Status::ok;  // of the inverse dynamics' outputs (a warning when a stance foot would lift)
  void start(double t) {
    for (Component* c : {static_cast<Component*>(&gait), static_cast<Component*>(&ik), static_cast<Component*>(&id),
                         static_cast<Component*>(&plant)})
      ASSERT_EQ(c->enterInitialization(1e-8, t, 2.0), Status::ok) << c->lastMessage();
    for (Component* c : {static_cast<Component*>(&gait), static_cast<Component*>(&ik), static_cast<Component*>(&id)})
      ASSERT_EQ(c->exitInitialization(), c == &id ? idStatus : Status::ok) << c->lastMessage();
    wire(gait, ik);
    wire(gait, id);
    wire(ik, id);
    wire(gait, plant, "init.");
    wire(ik, plant, "init.");
    wire(id, plant, "", idStatus == Status::warning);
  }
  // The gait's pelvis is upright, θ_c = 0: the plant starts at the ZYZ singularity (humanoid.md §7),
  // an expected state and no warning until the ZYZ rates (NaN there) are read; then one, once.
  void exitPlant() {
    ASSERT_EQ(plant.exitInitialization(), Status::ok) << plant.lastMessage();
    double x = 0.0;
    const ValueRef omega = test::ref(plant, "pelvis.wx"), rate = test::ref(plant, "pelvis.phi.dot");
    EXPECT_EQ(plant.getReal(&omega, 1, &x), Status::ok) << plant.lastMessage();
    ASSERT_EQ(plant.getReal(&rate, 1, &x), Status::warning);
    EXPECT_NE(plant.lastMessage().find("ZYZ rates singular at theta_c = 0"), std::string::npos) << plant.lastMessage();
    EXPECT_EQ(plant.getReal(&rate, 1, &x), Status::ok) << "reported once per stretch of NaN values";
  }
};

TEST(HumanoidRobustness, GaitRefusesParametersOutsideTheirPhysicalRangeNamingThem) {
  struct Case {
    const char* key;
    double value;
  };
  for (const Case& c : {Case{"gravity", 1e30}, Case{"gravity", 0.0}, Case{"gait.z_h", 0.0}, Case{"gait.step_time", -1.0},
                        Case{"gait.h_f", -0.1}}) {
    GaitComponent gait;
    ASSERT_EQ(set(gait, c.key, c.value), Status::ok);
    EXPECT_NE(gait.enterInitialization(1e-8, 0, 1), Status::ok) << c.key << " = " << c.value;
    EXPECT_NE(gait.lastMessage().find(std::string("'") + c.key + "'"), std::string::npos) << gait.lastMessage();
  }
  // In range one by one but together past the IPM's precision: the message names what to change.
  GaitComponent gait;
  ASSERT_EQ(set(gait, "gait.step_time", 5.0), Status::ok);  // w·T_s = 3.64 · 5 = 18.2 < 20: accepted
  EXPECT_EQ(gait.enterInitialization(1e-8, 0, 1), Status::ok) << gait.lastMessage();
  humanoid::GaitParameters p;
  p.stepTime = 6.0;  // w·T_s = 21.8
  try {
    humanoid::Gait g(p);
    ADD_FAILURE() << "w·T_s = 21.8 accepted";
  } catch (const core::InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("gait.step_time"), std::string::npos) << e.what();
  }
}

TEST(HumanoidRobustness, GaitInstancesShareNothing) {
  // A alone, then A interleaved call by call with B (other parameters), at the same communication
  // points: A's outputs are bit-identical.
  auto run = [](GaitComponent& a, GaitComponent* b) {
    std::vector<std::vector<double>> rows;
    for (GaitComponent* c : {&a, b})
      if (c) test::start(*c, 0.0, 1.0);
    double t = 0.0;
    for (int k = 0; k < 30; ++k) {
      rows.push_back(read(a));
      if (b) read(*b);
      for (GaitComponent* c : {&a, b}) {
        if (c) {
          EXPECT_EQ(c->doStep(t, 0.013), Status::ok) << c->lastMessage();
        }
      }
      t += 0.013;
    }
    return rows;
  };
  GaitComponent alone, a, b;
  for (GaitComponent* c : {&alone, &a}) ASSERT_EQ(set(*c, "gait.balanced", 1), Status::ok);
  ASSERT_EQ(set(b, "gait.l_s", 0.25), Status::ok);
  ASSERT_EQ(set(b, "gravity", 9.7), Status::ok);
  const auto reference = run(alone, nullptr), interleaved = run(a, &b);
  ASSERT_EQ(reference.size(), interleaved.size());
  for (std::size_t k = 0; k < reference.size(); ++k) EXPECT_EQ(firstDifference(a, reference[k], interleaved[k]), "") << k;
}

TEST(HumanoidRobustness, ZmpWithoutNormalForceIsFlaggedUndefinedAndFinite) {
  // g = 0 at rest: no normal force, so no ZMP. The components say so and output the stance sole point.
  Rig rig;
  for (Component* c : {static_cast<Component*>(&rig.gait), static_cast<Component*>(&rig.ik),
                       static_cast<Component*>(&rig.id), static_cast<Component*>(&rig.plant)})
    ASSERT_EQ(set(*c, "gravity", 0.0), Status::ok);
  // The gait needs g > 0 for its pendulum: drive the chain from the g = 9.81 gait's pose at rest.
  ASSERT_EQ(set(rig.gait, "gravity", 9.81), Status::ok);
  rig.idStatus = Status::warning;  // humanoid.md §10.4: f_z <= 0 warns "foot would lift"
  rig.start(0.0);
  for (const char* n : {"pelvis.vx", "pelvis.wx.dot", "pelvis.vx.dot", "pelvis.vz.dot"}) ASSERT_EQ(set(rig.id, n, 0.0), Status::ok);
  for (const auto& j : jointNames()) {
    ASSERT_EQ(set(rig.id, j + ".dot", 0.0), Status::ok);
    ASSERT_EQ(set(rig.id, j + ".ddot", 0.0), Status::ok);
    ASSERT_EQ(set(rig.plant, "init." + j + ".dot", 0.0), Status::ok);
    ASSERT_EQ(set(rig.plant, j + ".tau", 0.0), Status::ok);
  }
  ASSERT_EQ(set(rig.plant, "init.pelvis.vx", 0.0), Status::ok);
  rig.exitPlant();
  ASSERT_EQ(rig.plant.doStep(0.0, 1e-3), Status::ok) << rig.plant.lastMessage();
  const double Sx = get(rig.ik, "left.sole.x"), Sy = get(rig.ik, "left.sole.y");  // left stance at t = 0
  for (Component* c : {static_cast<Component*>(&rig.id), static_cast<Component*>(&rig.plant)}) {
    const std::string kind = c->info().kind;
    auto value = [&](const std::string& name) {  // the inverse dynamics may repeat its warning
      Value x;
      const Status s = getValue(*c, c->info().variables[test::ref(*c, name)], x);
      EXPECT_TRUE(s == Status::ok || (c == &rig.id && s == Status::warning)) << kind << " " << name << ": " << c->lastMessage();
      return toNumber(x);
    };
    EXPECT_EQ(value("zmp.defined"), 0.0) << kind;
    EXPECT_EQ(value("weld.normal_positive"), 0.0) << kind;
    EXPECT_EQ(value("weld.holds"), 0.0) << kind;
    // The documented stand-in: the stance sole point S (the plant has not moved in 1 ms at rest
    // without forces: 1e-9 m).
    EXPECT_NEAR(value("zmp.x"), Sx, 1e-9) << kind;
    EXPECT_NEAR(value("zmp.y"), Sy, 1e-9) << kind;
    // Every output finite, but the plant's ZYZ rates: NaN at θ_c = 0 (humanoid.md §7).
    const auto refs = outputs(*c);
    const auto values = read(*c);
    for (std::size_t i = 0; i < refs.size(); ++i) {
      const std::string& name = c->info().variables[refs[i]].name;
      EXPECT_EQ(std::isfinite(values[i]), !(c == &rig.plant && isZyzRate(name))) << kind << " " << name;
    }
  }
}

TEST(HumanoidRobustness, PlantProjectsAnInconsistentInitialStateOntoTheConstraints) {
  Rig rig;
  rig.start(0.1);
  // The toe off its lock by 1e-3 rad and every rate moved by 1e-3: neither the lock nor the weld holds.
  for (const auto& j : jointNames())
    ASSERT_EQ(set(rig.plant, "init." + j + ".dot", get(rig.ik, j + ".dot") + 1e-3), Status::ok);
  ASSERT_EQ(set(rig.plant, "init.left.toe", 1e-3), Status::ok);
  rig.exitPlant();
  EXPECT_NEAR(get(rig.plant, "init.position_projection"), 1e-3, 1e-15);  // the toe set back to its lock
  EXPECT_GT(get(rig.plant, "init.velocity_projection"), 1e-3);           // |J ν0| removed
  EXPECT_EQ(get(rig.plant, "left.toe"), 0.0);
  for (int k = 0; k < 10; ++k) ASSERT_EQ(rig.plant.doStep(0.1 + k * 1e-3, 1e-3), Status::ok) << rig.plant.lastMessage();
  EXPECT_LT(get(rig.plant, "constraint_residual"), 1e-8);  // humanoid.md §11.6 item 4
}

TEST(HumanoidRobustness, PlantWeldForceAtStartAnswersTheTorquesApplied) {
  // The weld force is algebraic: at t0, before any step, the plant under the inverse-dynamics
  // torques carries the inverse-dynamics ground wrench (inverse <-> forward, 1e-8 relative as in
  // the model test of the same identity).
  Rig rig;
  ASSERT_EQ(set(rig.id, "id.base_acceleration", 1), Status::ok);
  rig.start(0.2);
  rig.exitPlant();
  wire(rig.id, rig.plant);
  const double fz = get(rig.id, "left.ground.fz");
  EXPECT_GT(fz, 500.0);  // ~ M g = 589 N
  for (const char* n : {"fx", "fy", "fz", "nx", "ny", "nz"})
    EXPECT_NEAR(get(rig.plant, std::string("ground.") + n), get(rig.id, std::string("left.ground.") + n), 1e-8 * fz) << n;
  EXPECT_EQ(get(rig.plant, "zmp.defined"), 1.0);
}

TEST(HumanoidRobustness, PlantSaveRestoreAcrossASupportExchangeIsBitIdentical) {
  // V39: saved at 0.47 s, stepped across the exchange at 0.5 s to 0.55 s, restored, stepped again.
  Rig rig;
  rig.start(0.45);
  rig.exitPlant();
  const double h = 0.01;
  auto stepTo = [&](int from, int to, std::vector<std::vector<double>>* rows) {
    for (int k = from; k < to; ++k) {
      ASSERT_EQ(rig.plant.doStep(0.45 + k * h, h), Status::ok) << rig.plant.lastMessage();
      if (rows) rows->push_back(read(rig.plant));
    }
  };
  stepTo(0, 2, nullptr);
  ComponentState saved;
  ASSERT_EQ(rig.plant.saveState(saved), Status::ok) << rig.plant.lastMessage();
  std::vector<std::vector<double>> first, second;
  stepTo(2, 10, &first);
  ASSERT_EQ(get(rig.plant, "right.stance"), 1.0);  // the exchange happened
  ASSERT_EQ(rig.plant.restoreState(saved), Status::ok) << rig.plant.lastMessage();
  EXPECT_EQ(get(rig.plant, "left.stance"), 1.0);
  stepTo(2, 10, &second);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t k = 0; k < first.size(); ++k) EXPECT_EQ(firstDifference(rig.plant, first[k], second[k]), "") << "step " << k;
}

}  // namespace
}  // namespace mechsim::humanoid_plugin
