// The humanoid scenario files run end to end by the mechsim program with the real plugin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "mechsim/test/horizon.hpp"
#include "scenario_csv.hpp"
#include "walk_loop.hpp"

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

  // V29 (the App. A–C curves, plotted below): the thesis gives no numbers, and a snapshot of our own
  // output would not be an independent reference, so the plotted columns are checked against each
  // other instead. Feet flat and pelvis upright: θ_32 + θ_76 + θ_98 = 0 (round-off, 1e-12 rad).
  // Rates and accelerations equal central differences of the recorded angles and rates at 5 ms,
  // away from the exchange rows (the accelerations jump there): the O(h²) truncation stays below 1 %
  // of each column's range (measured: below 0.3 %).
  for (const char* side : {"left.", "right."}) {
    const std::string ik = std::string("ik.") + side;
    const auto h32 = r.values(ik + "hip_pitch [rad]"), k76 = r.values(ik + "knee [rad]"), a98 = r.values(ik + "ankle_pitch [rad]");
    for (std::size_t i = 0; i < t.size(); ++i) EXPECT_LT(std::abs(h32[i] + k76[i] + a98[i]), 1e-12) << side << t[i];
    for (const char* joint : {"hip_pitch", "knee", "ankle_pitch"}) {
      const auto q = r.values(ik + joint + " [rad]"), v = r.values(ik + joint + ".dot [rad/s]"),
                 a = r.values(ik + joint + ".ddot [rad/s2]");
      const auto range = [](const std::vector<double>& x) {
        return *std::max_element(x.begin(), x.end()) - *std::min_element(x.begin(), x.end());
      };
      for (std::size_t i = 1; i + 1 < t.size(); ++i) {
        if (i >= 99 && i <= 101) continue;  // the exchange at row 100 (t = 0.5 s)
        const double h = t[i + 1] - t[i - 1];
        EXPECT_NEAR((q[i + 1] - q[i - 1]) / h, v[i], 0.01 * range(v)) << side << joint << " t " << t[i];
        EXPECT_NEAR((v[i + 1] - v[i - 1]) / h, a[i], 0.01 * range(a)) << side << joint << " t " << t[i];
      }
    }
  }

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

// Mean |first| and |second| difference per row of the columns, leaving out every difference that
// spans an exchange row (a row whose stance differs from the row before).
struct Differences {
  double first = 0.0, second = 0.0;
  double ratio() const { return second / first; }
};

Differences meanDifferences(const std::vector<std::vector<double>>& columns, const std::vector<bool>& exchange) {
  double s1 = 0.0, s2 = 0.0;
  std::size_t n1 = 0, n2 = 0;
  for (const std::vector<double>& x : columns)
    for (std::size_t i = 1; i < x.size(); ++i) {
      if (exchange[i]) continue;
      s1 += std::abs(x[i] - x[i - 1]);
      ++n1;
      if (i + 1 == x.size() || exchange[i + 1]) continue;
      s2 += std::abs(x[i + 1] - 2.0 * x[i] + x[i - 1]);
      ++n2;
    }
  return {s1 / static_cast<double>(n1), s2 / static_cast<double>(n2)};
}

// No chatter. The walk's closed-loop torques id.tau, per 1 ms row, against the law of
// walk_loop.hpp and against the torques of the planned motion alone (the same inverse dynamics on
// the reference, open loop).
void expectTorquesWithoutChatter(const Results& r) {
  const auto t = r.values("time [s]"), leftStance = r.values("plant.left.stance [1]");
  std::vector<bool> exchange(t.size(), false);
  std::vector<std::size_t> exchangeRows;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (leftStance[i] != leftStance[i - 1]) {
      exchange[i] = true;
      exchangeRows.push_back(i);
    }
  // The plant switches the support where the gait does, at 0.5 s and 1 s (rows 500 and 1000).
  ASSERT_EQ(exchangeRows.size(), kSanitizedBuild ? 1u : 2u);
  for (std::size_t k = 0; k < exchangeRows.size(); ++k) EXPECT_EQ(exchangeRows[k], 500 * (k + 1));
  std::vector<std::string> joints;
  std::vector<std::vector<double>> closed, planned, correction;
  for (const std::string& header : r.header)
    if (header.rfind("id.", 0) == 0 && header.find(".tau [") != std::string::npos) {
      joints.push_back(header.substr(3, header.find(".tau [") - 3));
      closed.push_back(r.values(header));
    }
  ASSERT_EQ(joints.size(), std::size_t(humanoid::kJoints));  // in the model's joint order
  planned.assign(joints.size(), std::vector<double>(t.size()));
  const humanoid::HumanoidModel model;
  WalkLaw law(model);
  const PdGains gains{400.0, 40.0};  // the scenario's pd
  double worstLaw = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    Eigen::VectorXd q(humanoid::kNq), v(humanoid::kNv);
    const char* pose[] = {"qw [1]", "qx [1]", "qy [1]", "qz [1]", "x [m]", "y [m]", "z [m]"};
    const char* twist[] = {"wx [rad/s]", "wy [rad/s]", "wz [rad/s]", "vx [m/s]", "vy [m/s]", "vz [m/s]"};
    for (int k = 0; k < 7; ++k) q[k] = r.rows[i][r.column(std::string("plant.pelvis.") + pose[k])];
    for (int k = 0; k < 6; ++k) v[k] = r.rows[i][r.column(std::string("plant.pelvis.") + twist[k])];
    for (int j = 0; j < humanoid::kJoints; ++j) {
      const std::string& name = joints[static_cast<std::size_t>(j)];
      q[7 + j] = r.rows[i][r.column("plant." + name + " [rad]")];
      v[6 + j] = r.rows[i][r.column("plant." + name + ".dot [rad/s]")];
    }
    const humanoid::Side stance = leftStance[i] > 0.5 ? humanoid::Side::left : humanoid::Side::right;
    const Eigen::VectorXd tau = law.command(t[i], gains, q, v, stance), plan = law.planned(t[i]);
    for (std::size_t j = 0; j < joints.size(); ++j) {
      worstLaw = std::max(worstLaw, std::abs(tau[static_cast<Eigen::Index>(j)] - closed[j][i]));
      planned[j][i] = plan[static_cast<Eigen::Index>(j)];
    }
  }
  // Every row's torques are the law on the plant's state of the same row: the exchange feeds the
  // state through the PD and the inverse dynamics to the plant without a step's delay, and nothing
  // else (no ν̇ or λ of the held torques) is fed back. 1e-9 N.m: the same computation, the pelvis
  // quaternion through the CSV (measured 7e-12).
  EXPECT_LT(worstLaw, 1e-9);
  correction = closed;
  for (std::size_t j = 0; j < closed.size(); ++j)
    for (std::size_t i = 0; i < t.size(); ++i) correction[j][i] -= planned[j][i];
  // At each exchange the torques jump (the weld moves to the other foot, the pendulum acceleration
  // switches; ~810 N.m summed over the joints): it is the planned motion's jump, within 5 %
  // (measured 0.7 %; the rest is the PD's answer to the landing).
  for (std::size_t i : exchangeRows) {
    double jumpClosed = 0.0, jumpPlanned = 0.0;
    for (std::size_t j = 0; j < closed.size(); ++j) {
      jumpClosed += std::abs(closed[j][i] - closed[j][i - 1]);
      jumpPlanned += std::abs(planned[j][i] - planned[j][i - 1]);
    }
    EXPECT_NEAR(jumpClosed, jumpPlanned, 0.05 * jumpPlanned) << t[i];
  }
  // Between the exchanges, for a smooth torque of angular frequency w, |d2| / |d1| ~ w h. The planned
  // torques give 0.019 (w ~ 19 rad/s, the content of the 0.5 s steps); a one-step oscillation, a
  // mode z = -g of the loop, gives 1 + g. 0.05 allows w up to 50 rad/s (2.5 times the PD's 20 rad/s)
  // and fails for an alternating part of more than ~0.6 mN.m per joint on top of the measured
  // 0.0014 N.m/ms2 and 0.070 N.m/ms. (Counting the two exchange rows, the two jumps alone make the
  // ratio 0.78: one jump counts once in d1 and twice in d2.)
  const Differences dc = meanDifferences(closed, exchange), dp = meanDifferences(planned, exchange),
                    dd = meanDifferences(correction, exchange);
  EXPECT_LT(dc.ratio(), 0.05);
  // The loop changes the torques no faster than the planned motion does: mean |d1| within 5 % of the
  // planned torques' (measured 0.8 %, 1.2 % over the sanitizers' 0.6 s).
  EXPECT_NEAR(dc.first, dp.first, 0.05 * dp.first);
  // The PD's correction itself (2 % of the torques' d1) is no oscillation either: 0.1 against the
  // measured 0.034 (its transients after t0 and the landings, w ~ 20-35 rad/s); kd = 900 in the
  // scenario (one-step gain -0.9) makes it 0.23.
  EXPECT_LT(dd.ratio(), 0.1);
  std::printf("walk torques between the exchanges: mean |d1| %.4f N.m (planned %.4f), mean |d2| %.2e N.m, "
              "|d2|/|d1| %.4f (planned %.4f, PD correction %.4f); |id.tau - law on the row's state| <= %.1e N.m\n",
              dc.first, dp.first, dc.second, dc.ratio(), dp.ratio(), dd.ratio(), worstLaw);
}

TEST(HumanoidWalkScenario, TracksTheBalancedGaitWithTheZmpInsideTheSoleAndSmoothTorques) {
  const fs::path dir = kWork / "walk";
  // Both steps, or under the sanitizers the first one and the support exchange at 0.5 s (horizon.hpp).
  const std::string stop = kSanitizedBuild ? " --stop 0.6" : "";
  ASSERT_EQ(runMechsim(dir, "run '" + (kScenarios / "humanoid_walk.yaml").string() + "'" + stop), 0) << log(dir);
  const Results r = readCsv(dir / "humanoid_walk.csv");
  ASSERT_EQ(r.rows.size(), kSanitizedBuild ? 601u : 1001u);  // 0..1 s at 1 ms
  const auto t = r.values("time [s]");
  double worst = 0.0;
  for (const std::string& header : r.header) {
    if (header.rfind("ik.", 0) != 0) continue;
    const std::string joint = header.substr(3);
    const auto ref = r.values(header), plant = r.values("plant." + joint);
    for (std::size_t i = 0; i < t.size(); ++i) worst = std::max(worst, std::abs(ref[i] - plant[i]));
  }
  // Tracking error below 1e-3 rad on every joint, throughout.
  EXPECT_LT(worst, 1e-3);
  const auto leftStance = r.values("plant.left.stance [1]");
  const auto zx = r.values("plant.zmp.x [m]"), zy = r.values("plant.zmp.y [m]");
  const auto idx = r.values("id.zmp.x [m]"), idy = r.values("id.zmp.y [m]");
  const auto lx = r.values("gait.left.foot.x [m]"), ly = r.values("gait.left.foot.y [m]");
  const auto rx = r.values("gait.right.foot.x [m]"), ry = r.values("gait.right.foot.y [m]");
  const auto inside = r.values("plant.weld.cop_inside_sole [1]");
  const auto soleMargin = r.values("plant.weld.sole_margin [m]");
  const auto defined = r.values("plant.zmp.defined [1]"), idDefined = r.values("id.zmp.defined [1]");
  const auto residual = r.values("plant.constraint_residual [1]");
  // The model's documented default sole (parameters.hpp): 0.05 m heel, 0.256 m toe, 0.045 m half
  // width about S. The scenario sets no sole key.
  const double heel = 0.05, toe = 0.256, halfWidth = 0.045;
  double worstMargin = INFINITY, worstAt = 0.0, worstGap = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const bool left = leftStance[i] > 0.5;
    const double sx = left ? lx[i] : rx[i], sy = left ? ly[i] : ry[i];  // S under the ankle centre
    const double margin = std::min({zx[i] - sx + heel, toe - (zx[i] - sx), halfWidth - std::abs(zy[i] - sy)});
    if (margin < worstMargin) {
      worstMargin = margin;
      worstAt = t[i];
    }
    // Every row, t0 and the exchanges at 0.5 s and 1 s included: the plant's weld force answers the
    // torques of the same instant, so its ZMP is defined and inside the default sole.
    EXPECT_EQ(defined[i], 1.0) << t[i];
    EXPECT_EQ(idDefined[i], 1.0) << t[i];
    EXPECT_GT(margin, 0.0) << "plant ZMP outside the default sole at t = " << t[i];
    EXPECT_EQ(inside[i], 1.0) << t[i];
    // The plant's own margin, about the sole point of its welded foot rather than the gait's foothold:
    // the two differ by where the foot was welded (the tracking error at touch-down: 8e-5 m at most
    // in this run, 3e-5 m over most of it).
    EXPECT_NEAR(soleMargin[i], margin, 1e-4) << t[i];
    // Inverse <-> forward: with the weld-consistent pelvis acceleration the plant's KKT weld force
    // under the inverse-dynamics torques is the inverse-dynamics ground wrench, so the two ZMPs agree
    // to the round-off of two 36 x 36 solves (1e-9 m).
    worstGap = std::max({worstGap, std::abs(zx[i] - idx[i]), std::abs(zy[i] - idy[i])});
    EXPECT_LT(residual[i], 1e-8) << t[i];  // humanoid.md §11.6 item 4
  }
  EXPECT_LT(worstGap, 1e-9);
  std::printf("walk: smallest ZMP margin to the default sole's edge %.3e m at t = %.3f s; |plant - id| ZMP <= %.1e m\n",
              worstMargin, worstAt, worstGap);
  std::printf("walk: worst joint tracking error %.3e rad\n", worst);
  expectTorquesWithoutChatter(r);
}

// The modes and flags are Enumerations, Int64 and Booleans: item names, whole numbers and true/false
// are taken, and a value of another type is an error naming the variable, its type and the value.
TEST(HumanoidScenarioParameters, TypedModesTakeTheirValuesAndRefuseOthers) {
  const fs::path dir = kWork / "typed";
  const std::string walk = "run '" + (kScenarios / "humanoid_walk.yaml").string() + "' --stop 0.002 -o typed.csv";
  // --set COMPONENT.VARIABLE: the components gait and id have variables gait.* and id.*.
  EXPECT_EQ(runMechsim(dir, walk + " --set gait.gait.n_steps=3 --set gait.gait.first_swing=right --set id.id.method=noc "
                                   "--set id.id.mode=physical --set plant.contact.first_stance=left "
                                   "--set gait.gait.balanced=false"),
            0)
      << log(dir);
  const std::pair<const char*, const char*> wrong[] = {
      {"gait.gait.balanced=1", "'gait.balanced' is Boolean, but '1' is neither true nor false"},
      {"gait.gait.n_steps=2.5", "'gait.n_steps' is Int64, but '2.5' is not a whole number"},
      {"id.id.method=1", "'id.method' is Enumeration, but '1' is none of its items (noc, rnea)"},
      {"plant.contact.mode=flight", "'contact.mode' is Enumeration, but 'flight' is none of its items (alternating, none)"},
  };
  for (const auto& [assignment, message] : wrong) {
    EXPECT_EQ(runMechsim(dir, walk + " --set " + assignment), 1) << assignment;
    EXPECT_NE(log(dir).find(message), std::string::npos) << assignment << ":\n" << log(dir);
  }
}

}  // namespace
}  // namespace mechsim::test
