// The humanoid scenario files run end to end by the mechsim program with the real plugin.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario_csv.hpp"

namespace mechsim::test {
namespace {

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(MECHSIM_SOURCE_DIR) / "scenarios";
const fs::path kWork = fs::temp_directory_path() / "mechsim_humanoid_scenarios";

TEST(HumanoidThesisScenario, RunsAndPlotsTheThesisFigures) {
  const fs::path dir = kWork / "thesis";
  ASSERT_EQ(runMechsim(dir, "run '" + (kScenarios / "humanoid_thesis.yaml").string() + "'"), 0) << log(dir);
  const Results r = readCsv(dir / "humanoid_thesis.csv");
  ASSERT_EQ(r.rows.size(), 201u);  // 0..1 s at 5 ms
  const auto t = r.values("time [s]");
  const auto leftStance = r.values("gait.left.stance [1]");
  const auto leftAnkle = r.values("id.left.ankle_pitch.tau [N.m]"), rightAnkle = r.values("id.right.ankle_pitch.tau [N.m]");
  const auto zmpY = r.values("id.zmp.y [m]");
  for (std::size_t i = 0; i < t.size(); ++i) {
    // V24: the planar gait has no frontal torques (1e-9 N.m, spec).
    for (const char* n : {"hip_roll", "ankle_roll", "ankle_yaw"})
      for (const char* s : {"left.", "right."})
        EXPECT_LT(std::abs(r.rows[i][r.column(std::string("id.") + s + n + ".tau [N.m]")]), 1e-9) << t[i];
    // V25: the stance ankle torque is the same constant on both legs (1e-9 N.m as in the model test;
    // the CSV keeps 17 digits).
    const double stanceAnkle = leftStance[i] > 0.5 ? leftAnkle[i] : rightAnkle[i];
    EXPECT_NEAR(stanceAnkle, leftAnkle[0], 1e-9) << t[i];
    // The planar gait's ZMP (reported, physical mode) stays medial of the stance foot: between the
    // feet, more than half the 0.2107 m offset away from the stance sole.
    const double stanceY = leftStance[i] > 0.5 ? 0.2107 : -0.2107;
    EXPECT_GT(std::abs(zmpY[i] - stanceY), 0.2107 / 2) << t[i];
    EXPECT_LT(std::abs(zmpY[i]), 0.2107) << t[i];
  }
  // V28: the angles are continuous at the support exchange, the torques jump (the foot force and
  // the IPM acceleration switch). Row 100 is t = 0.5 s; neighbours 5 ms apart move the angles by
  // at most ~|rate| 5 ms < 0.02 rad.
  ASSERT_NEAR(t[100], 0.5, 1e-12);
  const auto hip = r.values("ik.right.hip_pitch [rad]"), hipTau = r.values("id.right.hip_pitch.tau [N.m]");
  EXPECT_LT(std::abs(hip[100] - hip[99]), 0.02);
  EXPECT_GT(std::abs(hipTau[100] - hipTau[99]), 5.0);

  ASSERT_EQ(runMechsim(dir, "plot humanoid_thesis.csv"), 0) << log(dir);
  for (const char* png : {"humanoid_thesis_id_N.m.png", "humanoid_thesis_ik_rad.png", "humanoid_thesis_ik_rad_s.png",
                          "humanoid_thesis_ik_rad_s2.png", "humanoid_thesis_id_m.png"}) {
    ASSERT_TRUE(fs::exists(dir / png)) << png;
    EXPECT_GT(fs::file_size(dir / png), 10000u) << png;  // a drawn chart, not an empty canvas
  }
}

}  // namespace
}  // namespace mechsim::test
