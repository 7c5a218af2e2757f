// controller.pd<N> through its Component interface: a hand-computed answer, gain combination,
// feedthrough declarations, parameter validation, lifecycle and save/restore, and the trajectory
// block's own parameter validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "component_driver.hpp"
#include "mechsim/blocks/pd_controller.hpp"
#include "mechsim/blocks/quintic_trajectory.hpp"

namespace mechsim::test {
namespace {

using blocks::PdController;

void initialize(Component& c) {
  ASSERT_EQ(c.enterInitialization(0.0, 0.0, 1.0), Status::ok) << c.lastMessage();
  ASSERT_EQ(c.exitInitialization(), Status::ok) << c.lastMessage();
}

TEST(PdController, KnownAnswer) {
  PdController pd(3);
  set(pd, "kp", 4.0);
  set(pd, "kd", 2.0);
  set(pd, "kp[2]", 6.0);   // channel 2: Kp = 10
  set(pd, "kd[3]", 0.5);   // channel 3: Kd = 2.5
  initialize(pd);
  setPort(pd, "x_d", {1.0, 2.0, -1.0});
  setPort(pd, "x", {0.5, 2.5, -1.0});
  setPort(pd, "v_d", {0.25, 0.0, 1.0});
  setPort(pd, "v", {0.0, 0.5, -1.0});
  setPort(pd, "a_d", {0.125, -3.0, 0.0});
  // By hand, all terms exact in binary:
  //   1: 0.125 + 2·0.25    + 4·0.5   = 2.625
  //   2: −3    + 2·(−0.5)  + 10·(−0.5) = −9
  //   3: 0     + 2.5·2     + 4·0     = 5
  const std::vector<double> expected = {2.625, -9.0, 5.0};
  EXPECT_EQ(getPort(pd, "a_cmd"), expected);
  // Feedthrough: a new input changes the output at the same instant, without a step.
  set(pd, "x[1]", 0.0);
  EXPECT_EQ(get(pd, "a_cmd[1]"), 4.625);
  ASSERT_EQ(pd.doStep(0.0, 0.1), Status::ok) << pd.lastMessage();
  EXPECT_EQ(get(pd, "a_cmd[1]"), 4.625);  // stateless: a step changes nothing
}

TEST(PdController, ZeroGainsPassTheFeedforwardThrough) {
  PdController pd(6);
  initialize(pd);
  const std::vector<double> feedforward = {1, -2, 3, -4, 5, -6};
  setPort(pd, "a_d", feedforward);
  setPort(pd, "x_d", {9, 9, 9, 9, 9, 9});
  setPort(pd, "v", {7, 7, 7, 7, 7, 7});
  EXPECT_EQ(getPort(pd, "a_cmd"), feedforward);
}

TEST(PdController, DeclaresPortsAndPerChannelFeedthrough) {
  for (int width : blocks::kPdWidths) {
    PdController pd(width);
    const ComponentInfo& info = pd.info();
    EXPECT_EQ(info.kind, "controller.pd" + std::to_string(width));
    for (const char* name : {"x_d", "v_d", "a_d", "x", "v"}) {
      EXPECT_EQ(port(pd, name).causality, Causality::input) << name;
      EXPECT_EQ(port(pd, name).elements.size(), static_cast<std::size_t>(width)) << name;
    }
    const Port& out = port(pd, "a_cmd");
    ASSERT_EQ(out.elements.size(), static_cast<std::size_t>(width));
    for (int i = 0; i < width; ++i) {
      const std::string index = "[" + std::to_string(i + 1) + "]";
      std::vector<ValueRef> expected;
      for (const char* name : {"x_d", "v_d", "a_d", "x", "v"}) expected.push_back(valueRef(pd, name + index));
      std::vector<ValueRef> declared = info.variables[out.elements[i]].dependsOn;
      std::sort(expected.begin(), expected.end());
      std::sort(declared.begin(), declared.end());
      EXPECT_EQ(declared, expected) << "a_cmd" << index;
    }
  }
}

TEST(PdController, RefusesNegativeGainsNamingTheParameter) {
  for (const char* name : {"kp", "kd", "kp[2]", "kd[3]"}) {
    PdController pd(3);
    set(pd, name, -1.0);
    EXPECT_EQ(pd.enterInitialization(0.0, 0.0, 1.0), Status::error) << name;
    EXPECT_NE(pd.lastMessage().find(std::string("parameter '") + name + "' must be >= 0"), std::string::npos)
        << pd.lastMessage();
  }
  PdController pd(3);
  const ValueRef kp = valueRef(pd, "kp");
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(pd.setReal(&kp, 1, &inf), Status::error);  // non-finite is refused by setReal itself
  EXPECT_NE(pd.lastMessage().find("'kp'"), std::string::npos) << pd.lastMessage();
}

TEST(PdController, GainsAreFixedAfterInitialization) {
  PdController pd(1);
  initialize(pd);
  const ValueRef kp = valueRef(pd, "kp");
  const double value = 3.0;
  EXPECT_EQ(pd.setReal(&kp, 1, &value), Status::error);
}

TEST(PdController, SaveAndRestoreReproduceTheOutputs) {
  PdController pd(2);
  set(pd, "kp", 1.0);
  initialize(pd);
  setPort(pd, "x_d", {1.0, 2.0});
  ComponentState state;
  ASSERT_EQ(pd.saveState(state), Status::ok);
  const std::vector<double> before = getPort(pd, "a_cmd");
  setPort(pd, "x_d", {-5.0, 7.0});
  EXPECT_NE(getPort(pd, "a_cmd"), before);
  ASSERT_EQ(pd.restoreState(state), Status::ok) << pd.lastMessage();
  EXPECT_EQ(getPort(pd, "a_cmd"), before);
}

TEST(QuinticTrajectoryParameters, RefusesNonPositiveDurationNamingIt) {
  for (double duration : {0.0, -2.0}) {
    blocks::QuinticTrajectory trajectory;
    set(trajectory, "duration", duration);
    EXPECT_EQ(trajectory.enterInitialization(0.0, 0.0, 1.0), Status::error);
    EXPECT_NE(trajectory.lastMessage().find("parameter 'duration' must be > 0"), std::string::npos)
        << trajectory.lastMessage();
  }
}

TEST(QuinticTrajectoryParameters, OutputsDependOnTimeOnly) {
  blocks::QuinticTrajectory trajectory;
  const ComponentInfo& info = trajectory.info();
  int outputs = 0;
  for (const auto& v : info.variables) {
    EXPECT_NE(v.causality, Causality::input) << v.name;
    if (v.causality == Causality::output) {
      ++outputs;
      EXPECT_TRUE(v.dependsOn.empty()) << v.name;
    }
  }
  EXPECT_EQ(outputs, 6 * 3 + 3 * 2);
  EXPECT_EQ(port(trajectory, "position").elements.size(), 6u);
  EXPECT_EQ(port(trajectory, "angular_acceleration").elements.size(), 3u);
}

TEST(QuinticTrajectoryParameters, OutputsAreAtTheCurrentTimeAfterInitializationAndSteps) {
  blocks::QuinticTrajectory trajectory;
  set(trajectory, "end.x", 2.0);
  set(trajectory, "start_time", 1.0);
  set(trajectory, "duration", 2.0);
  ASSERT_EQ(trajectory.enterInitialization(0.0, 2.0, 5.0), Status::ok);  // starts mid-motion
  ASSERT_EQ(trajectory.exitInitialization(), Status::ok);
  // τ = ½ at t = 2: x = 1, ẋ = (15/8)·2/2, exact in binary.
  EXPECT_EQ(get(trajectory, "position.x"), 1.0);
  EXPECT_EQ(get(trajectory, "velocity.x"), 1.875);
  ASSERT_EQ(trajectory.doStep(2.0, 1.0), Status::ok);
  EXPECT_EQ(get(trajectory, "position.x"), 2.0);
  EXPECT_EQ(get(trajectory, "velocity.x"), 0.0);
}

}  // namespace
}  // namespace mechsim::test
