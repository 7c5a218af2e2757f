// V40: error and warning messages name the component, the chain and the reason (IK, ZYZ, CoP /
// lifting foot, double support, R0 range). The component kind comes from info().kind; the chain
// and reason texts are those of humanoid.md §8.2, §7, §10.4 and §9.3.
#include <gtest/gtest.h>

#include "component_driver.hpp"
#include "mechsim/humanoid_plugin/gait_component.hpp"
#include "mechsim/humanoid_plugin/humanoid_mechanism.hpp"
#include "mechsim/humanoid_plugin/ik_component.hpp"
#include "mechsim/humanoid_plugin/inverse_dynamics_component.hpp"

namespace mechsim::humanoid_plugin {
namespace {

using test::get;
using test::set;

void expectNames(const std::string& message, std::initializer_list<const char*> parts) {
  for (const char* p : parts) EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' missing in: " << message;
}

// The outputs of `from` copied into the inputs of `to` with the same names.
void feed(Component& from, Component& to) {
  for (const auto& v : to.info().variables)
    if (v.causality == Causality::input)
      for (const auto& w : from.info().variables)
        if (w.causality == Causality::output && w.name == v.name) {
          ASSERT_EQ(set(to, v.name, get(from, w.name)), Status::ok) << to.lastMessage();
        }
}

Status read(Component& c, const std::string& name) {
  const ValueRef r = test::ref(c, name);
  double x = 0.0;
  return c.getReal(&r, 1, &x);
}

TEST(HumanoidMessages, IkOutOfReachNamesComponentLegAndReason) {
  GaitComponent gait;
  IkComponent ik;
  test::start(gait);
  test::start(ik);
  feed(gait, ik);
  ASSERT_EQ(set(ik, "left.foot.z", -0.5), Status::ok);  // pelvis at ~0.8 m: the ankle ~1.3 m below it
  EXPECT_EQ(read(ik, "left.knee"), Status::error);
  expectNames(ik.lastMessage(), {ik.info().kind.c_str(), "left leg", "out of reach"});
}

TEST(HumanoidMessages, GroundWrenchWarningsNameComponentFootAndReason) {
  GaitComponent gait;
  IkComponent ik;
  InverseDynamicsComponent id;  // default set: physical mode
  test::start(gait);
  test::start(ik);
  test::start(id);
  ASSERT_EQ(gait.doStep(0.0, 0.2), Status::ok) << gait.lastMessage();  // left stance, right swing
  feed(gait, ik);
  feed(gait, id);
  feed(ik, id);  // joint states
  EXPECT_EQ(read(id, "left.knee.tau"), Status::ok) << id.lastMessage();  // single support: nothing to report

  ASSERT_EQ(set(id, "right.stance", 1.0), Status::ok);  // both feet declared stance
  EXPECT_EQ(read(id, "left.knee.tau"), Status::warning);
  expectNames(id.lastMessage(), {id.info().kind.c_str(), "double support is statically indeterminate; minimum-norm split"});

  ASSERT_EQ(set(id, "right.stance", 0.0), Status::ok);
  // Pelvis accelerating downwards at 30 m/s² (> g): the stance foot would have to pull the ground.
  ASSERT_EQ(set(id, "pelvis.vz.dot", -30.0), Status::ok);
  EXPECT_EQ(read(id, "left.knee.tau"), Status::warning);
  expectNames(id.lastMessage(), {id.info().kind.c_str(), "left foot would lift", "ZMP undefined"});
  EXPECT_EQ(get(id, "weld.normal_positive"), 0.0);

  ASSERT_EQ(set(id, "left.stance", 0.0), Status::ok);
  EXPECT_EQ(read(id, "left.knee.tau"), Status::warning);
  expectNames(id.lastMessage(), {id.info().kind.c_str(), "no stance foot", "base residual"});
}

TEST(HumanoidMessages, R0OutsideItsRangeNamesComponentAndRange) {
  GaitComponent gait;
  ASSERT_EQ(set(gait, "gait.mode", 1.0), Status::ok);  // R0, defined on [0, T] = [0, 0.25] s
  test::start(gait);
  ASSERT_EQ(gait.doStep(0.0, 0.3), Status::ok) << gait.lastMessage();  // outputs are evaluated when read
  EXPECT_EQ(read(gait, "pelvis.x"), Status::error);
  expectNames(gait.lastMessage(), {gait.info().kind.c_str(), "R0 is defined on [0, 0.25] s", "t = 0.3"});
}

TEST(HumanoidMessages, ZyzDegenerateNamesTheFrameAndConvention) {
  HumanoidMechanism m;
  JointState j{Eigen::VectorXd::Zero(29), Eigen::VectorXd::Zero(28), Eigen::VectorXd::Zero(28)};
  j.q[0] = 1.0;
  TaskState x;
  const Outcome o = m.forwardKinematics(j, x);
  EXPECT_EQ(o.status, Status::warning);
  expectNames(o.message, {"humanoid forwardKinematics", "pelvis", "ZYZ degenerate", "psi set to 0"});
}

}  // namespace
}  // namespace mechsim::humanoid_plugin
