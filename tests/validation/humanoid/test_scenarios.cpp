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

namespace mechsim::test {
namespace {

TEST(HumanoidWalkScenario, TracksTheBalancedGaitWithTheZmpInsideTheSole) {
  const fs::path dir = kWork / "walk";
  ASSERT_EQ(runMechsim(dir, "run '" + (kScenarios / "humanoid_walk.yaml").string() + "'"), 0) << log(dir);
  const Results r = readCsv(dir / "humanoid_walk.csv");
  ASSERT_EQ(r.rows.size(), 1001u);  // 0..1 s at 1 ms
  const auto t = r.values("time [s]");
  double worst = 0.0;
  for (const std::string& header : r.header) {
    if (header.rfind("ik.", 0) != 0) continue;
    const std::string joint = header.substr(3);
    const auto ref = r.values(header), plant = r.values("plant." + joint);
    for (std::size_t i = 0; i < t.size(); ++i) worst = std::max(worst, std::abs(ref[i] - plant[i]));
  }
  // Issue 5: tracking error below 1e-3 rad on every joint, throughout.
  EXPECT_LT(worst, 1e-3);
  const auto leftStance = r.values("plant.left.stance [1]");
  const auto zx = r.values("plant.zmp.x [m]"), zy = r.values("plant.zmp.y [m]");
  const auto idx = r.values("id.zmp.x [m]"), idy = r.values("id.zmp.y [m]");
  const auto lx = r.values("gait.left.foot.x [m]"), ly = r.values("gait.left.foot.y [m]");
  const auto rx = r.values("gait.right.foot.x [m]"), ry = r.values("gait.right.foot.y [m]");
  const auto inside = r.values("plant.weld.cop_inside_sole [1]");
  const auto residual = r.values("plant.constraint_residual [1]");
  for (std::size_t i = 0; i < t.size(); ++i) {
    const bool left = leftStance[i] > 0.5;
    const double sx = left ? lx[i] : rx[i], sy = left ? ly[i] : ry[i];  // S under the ankle centre
    // The sole of the scenario: 0.06 m heel, 0.256 m toe, 0.045 m half width about S.
    auto inSole = [&](double x, double y) { return x - sx >= -0.06 && x - sx <= 0.256 && std::abs(y - sy) <= 0.045; };
    // At t = 1 s the plant welds the left foot for a third step the two-step gait does not have
    // (its accelerations are still those of the right stance), so the last row is left out.
    const bool end = std::abs(t[i] - 1.0) < 1e-9;
    if (!end) {
      EXPECT_TRUE(inSole(idx[i], idy[i])) << "inverse-dynamics ZMP at t = " << t[i];
    }
    // The plant's weld force at t0 and right after a support exchange reflects the torques held over
    // the previous step (computed for the other support): only the rows in between are physical.
    const bool exchange = i == 0 || std::abs(t[i] - 0.5) < 1e-9 || end;
    if (!exchange) {
      EXPECT_TRUE(inSole(zx[i], zy[i])) << "plant ZMP at t = " << t[i];
      EXPECT_EQ(inside[i], 1.0) << t[i];
    }
    EXPECT_LT(residual[i], 1e-8) << t[i];  // spec §11.6 item 4
  }
  std::printf("walk: worst joint tracking error %.3e rad\n", worst);
}

}  // namespace
}  // namespace mechsim::test
