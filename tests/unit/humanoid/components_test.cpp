// The humanoid components driven directly: gait -> IK -> inverse dynamics agree with the model
// functions they wrap, the parameter set and overrides are applied, and bad input is refused with a
// message naming the element.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

#include "component_driver.hpp"
#include "mechsim/humanoid/gait.hpp"
#include "mechsim/humanoid/inverse_dynamics.hpp"
#include "mechsim/humanoid_plugin/gait_component.hpp"
#include "mechsim/humanoid_plugin/ik_component.hpp"
#include "mechsim/humanoid_plugin/inverse_dynamics_component.hpp"
#include "mechsim/humanoid_plugin/joint_variables.hpp"

namespace mechsim::humanoid_plugin {
namespace {

using test::get;
using test::set;

// Copies every output of `from` whose name is an input of `to`.
void wire(Component& from, Component& to) {
  for (const auto& v : to.info().variables) {
    if (v.causality != Causality::input) continue;
    for (const auto& w : from.info().variables)
      if (w.causality == Causality::output && w.name == v.name) {
        ASSERT_EQ(set(to, v.name, get(from, w.name)), Status::ok) << to.lastMessage();
      }
  }
}

struct Chain {
  GaitComponent gait;
  IkComponent ik;
  InverseDynamicsComponent id;
  void start() {
    test::start(gait);
    test::start(ik);
    test::start(id);
  }
  // Steps to t (from 0) and exchanges.
  void at(double t) {
    if (t > 0) {
      ASSERT_EQ(gait.doStep(0.0, t), Status::ok) << gait.lastMessage();
    }
    wire(gait, ik);
    wire(gait, id);
    wire(ik, id);
  }
};

TEST(HumanoidComponents, ChainReproducesTheModelInThesisMode) {
  const double t = 0.3;  // right leg swinging
  Chain c;
  ASSERT_EQ(set(c.id, "parameter_set", 1), Status::ok);
  c.start();
  c.at(t);

  const humanoid::HumanoidModel model(humanoid::HumanoidParameters::thesisSet());
  const humanoid::GaitSample g = humanoid::Gait(humanoid::GaitParameters{}).sample(t);
  const humanoid::IkTarget target = g.ikTarget();
  Eigen::VectorXd q, v, a;
  humanoid::LegIk(model).solve(target, humanoid::IkLevel::acceleration, q, v, a);
  humanoid::InverseDynamicsResult r;
  humanoid::HumanoidInverseDynamics(model).compute(q, v, a, g.stance, r);

  const auto& names = jointNames();
  for (int j = 0; j < humanoid::kJoints; ++j) {
    const std::string& n = names[static_cast<std::size_t>(j)];
    // The same closed forms; the component only adds the identity quaternion round trip (exact).
    EXPECT_NEAR(get(c.ik, n), q[7 + j], 1e-12) << n;
    EXPECT_NEAR(get(c.ik, n + ".dot"), v[6 + j], 1e-12) << n;
    EXPECT_NEAR(get(c.ik, n + ".ddot"), a[6 + j], 1e-12) << n;
    // Torques up to ~60 N.m from the same sums: 1e-10 N.m is round-off.
    EXPECT_NEAR(get(c.id, n + ".tau"), r.tau[j], 1e-10) << n;
  }
  // V24 through the component: the frontal torques of the planar gait vanish.
  for (const char* n : {"left.hip_roll.tau", "right.hip_roll.tau", "left.ankle_roll.tau", "left.ankle_yaw.tau"})
    EXPECT_NEAR(get(c.id, n), 0.0, 1e-9) << n;
  // Thesis mode still reports the physical-mode ZMP; the planar gait has no sway, so it lies
  // ~0.2 m medial of the stance (left) foot and the weld would not hold.
  EXPECT_EQ(get(c.id, "weld.cop_inside_sole"), 0.0);
  EXPECT_LT(get(c.id, "zmp.y"), 0.2107 - 0.1);
  EXPECT_NEAR(get(c.id, "zmp.z"), 0.0, 1e-12);  // on the sole plane z = 0 (flat foot, S on the ground)
  // The sole margin by hand: the ZMP relative to the stance sole point S (the flat left foot faces +x,
  // so foot and world axes agree) against heel, toe and half width; about 0.045 - 0.2 m: outside.
  const humanoid::HumanoidParameters& p = model.parameters();
  const double x = get(c.id, "zmp.x") - g.ankle[0].position.x(), y = get(c.id, "zmp.y") - g.ankle[0].position.y();
  const double margin = std::min({x + p.soleHeel, p.soleToe - x, p.soleHalfWidth - std::abs(y)});
  EXPECT_LT(margin, -0.1);
  EXPECT_NEAR(get(c.id, "weld.sole_margin"), margin, 1e-12);
}

TEST(HumanoidComponents, WeldedBaseAccelerationEqualsTheGaitsOwn) {
  // The gait keeps the stance foot fixed, so the pelvis acceleration that welds it (from the joint
  // accelerations) is the gait's own: the torques must agree with id.base_acceleration = input.
  for (double t : {0.1, 0.37, 0.62}) {
    Chain input, welded;
    ASSERT_EQ(set(welded.id, "id.base_acceleration", 1), Status::ok);
    input.start();
    welded.start();
    input.at(t);
    welded.at(t);
    for (const auto& n : jointNames()) {
      const double tau = get(input.id, n + ".tau");
      // The two differ by the 6x6 solve of the weld Jacobian: 1e-9 relative to the largest torque (~60 N.m).
      EXPECT_NEAR(get(welded.id, n + ".tau"), tau, 1e-9 * 60) << n << " at t = " << t;
    }
  }
}

TEST(HumanoidComponents, ParameterSetAndOverrides) {
  InverseDynamicsComponent thesis, overridden, bad;
  ASSERT_EQ(set(thesis, "parameter_set", 1), Status::ok);
  ASSERT_EQ(set(overridden, "parameter_set", 1), Status::ok);
  ASSERT_EQ(set(overridden, "id.mode", 0), Status::ok);
  // parameter_set is an Enumeration of default (0) and thesis (1): 2 is refused when it is set.
  EXPECT_EQ(set(bad, "parameter_set", 2), Status::error);
  EXPECT_NE(bad.lastMessage().find("2 is no item of Enumeration 'parameter_set' (default, thesis)"), std::string::npos)
      << bad.lastMessage();
  // Physical mode balances the base rows; thesis mode leaves them (the weight is not carried).
  Chain a, b;
  ASSERT_EQ(set(a.id, "parameter_set", 1), Status::ok);
  ASSERT_EQ(set(b.id, "parameter_set", 1), Status::ok);
  ASSERT_EQ(set(b.id, "id.mode", 0), Status::ok);
  a.start();
  b.start();
  a.at(0.2);
  b.at(0.2);
  EXPECT_GT(std::abs(get(a.id, "base_residual.fz")), 500.0);  // ~ M g = 589 N not balanced
  EXPECT_NEAR(get(b.id, "base_residual.fz"), 0.0, 1e-9);     // balanced to round-off of ~600 N
  EXPECT_NEAR(get(b.id, "left.ground.fz"), get(a.id, "left.ground.fz"), 1e-9);  // both report the physical wrench
}

TEST(HumanoidComponents, BadInputNamesTheElement) {
  Chain c;
  c.start();
  c.at(0.0);
  for (const char* q : {"pelvis.qw", "pelvis.qx", "pelvis.qy", "pelvis.qz"}) ASSERT_EQ(set(c.ik, q, 0.0), Status::ok);
  double x = 0;
  const ValueRef r = test::ref(c.ik, "left.knee");
  EXPECT_EQ(c.ik.getReal(&r, 1, &x), Status::error);
  EXPECT_NE(c.ik.lastMessage().find("pelvis"), std::string::npos) << c.ik.lastMessage();

  Chain far;
  far.start();
  far.at(0.0);
  ASSERT_EQ(set(far.ik, "right.foot.z", -0.5), Status::ok);
  const ValueRef k = test::ref(far.ik, "right.knee");
  EXPECT_EQ(far.ik.getReal(&k, 1, &x), Status::error);
  EXPECT_NE(far.ik.lastMessage().find("right leg: out of reach"), std::string::npos) << far.ik.lastMessage();

  // gait.datum is an Enumeration: a value that is none of its items is refused when set.
  GaitComponent gait;
  EXPECT_EQ(set(gait, "gait.datum", 3), Status::error);
  EXPECT_NE(gait.lastMessage().find("3 is no item of Enumeration 'gait.datum' (A1, A2)"), std::string::npos)
      << gait.lastMessage();
  // gait.n_steps is an Int64 with a range, checked when the gait is built.
  ASSERT_EQ(set(gait, "gait.n_steps", 1000), Status::ok);
  EXPECT_NE(gait.enterInitialization(1e-8, 0, 1), Status::ok);
  EXPECT_NE(gait.lastMessage().find("parameter 'gait.n_steps' must be in [0, 999], got 1000"), std::string::npos)
      << gait.lastMessage();
}

}  // namespace
}  // namespace mechsim::humanoid_plugin
