#pragma once
// The RUS thesis test motion (App. B; rus6.md §4.4) as a trajectory.quintic instance, initialised
// at t = 0 and ready to step: p_i = (0, 0, 0.3) m, p_f = (0.07, 0.15, 0.25) m, β_i = 0,
// β_f = (15°, 30°, 5°) exactly (erratum T10: the thesis's radian values are truncated), t_f = 10 s.
#include <memory>

#include "component_driver.hpp"
#include "mechsim/blocks/quintic_trajectory.hpp"

namespace mechsim::test {

inline constexpr double kDegree = 3.14159265358979323846 / 180.0;

inline std::unique_ptr<blocks::QuinticTrajectory> makeThesisTrajectory() {
  auto trajectory = std::make_unique<blocks::QuinticTrajectory>();
  blocks::QuinticTrajectory& c = *trajectory;
  set(c, "start.z", 0.3);
  set(c, "end.x", 0.07);
  set(c, "end.y", 0.15);
  set(c, "end.z", 0.25);
  set(c, "end.alpha", 15 * kDegree);
  set(c, "end.beta", 30 * kDegree);
  set(c, "end.gamma", 5 * kDegree);
  set(c, "start_time", 0.0);
  set(c, "duration", 10.0);
  EXPECT_EQ(c.enterInitialization(0.0, 0.0, 10.0), Status::ok) << c.lastMessage();
  EXPECT_EQ(c.exitInitialization(), Status::ok) << c.lastMessage();
  return trajectory;
}

}  // namespace mechsim::test
