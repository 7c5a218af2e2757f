// rus6.md §10 tests 1–3: the thesis trajectory against the Appendix B tables (B13), (B14) under the
// truncation rule of rus6.md §8, its end values, and the world twist of rus6.md §5.1 against finite
// differences.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "mechsim/core/rotations.hpp"
#include "mechsim/rus6/thesis_trajectory.hpp"
#include "mechsim/test/finite_difference.hpp"

namespace {

using mechsim::rus6::thesisTrajectory;

// App. B (B13): t | x y z | xd yd zd | xdd ydd zdd (m, m/s, m/s²), as printed.
const char* const kLinear[11][9] = {
    {"0", "0", "0.3", "0", "0", "0", "0", "0", "0"},
    {"0.5e-3", "1.2e-3", "0.299", "1.7e-3", "3.6e-3", "-1.2e-3", "3.4e-3", "6.4e-3", "-2.1e-3"},
    {"0.4e-2", "8.6e-3", "0.297", "5.3e-3", "1.15e-2", "-3.8e-3", "4e-3", "8.6e-3", "-2.8e-3"},
    {"1.14e-2", "2.44e-2", "0.291", "9.2e-3", "1.98e-2", "-6.6e-3", "3.5e-3", "7.5e-3", "-2.5e-3"},
    {"2.22e-2", "4.76e-2", "0.284", "1.2e-2", "2.59e-2", "-8.6e-3", "2e-3", "4.3e-3", "-1.4e-3"},
    {"3.5e-2", "7.5e-2", "0.275", "1.31e-2", "2.81e-2", "-9.3e-3", "-5.82e-18", "-1.24e-17", "4.16e-18"},
    {"4.77e-2", "0.102", "0.265", "1.20e-2", "2.59e-2", "-8.6e-3", "-2e-3", "-4.3e-3", "1.4e-3"},
    {"5.85e-2", "0.125", "0.258", "9.2e-3", "1.98e-2", "-6.6e-3", "-3.5e-3", "-7.5e-3", "2.5e-3"},
    {"6.59e-2", "0.141", "0.252", "5.3e-3", "1.15e-2", "-3.8e-3", "-4e-3", "-8.6e-3", "2.8e-3"},
    {"6.94e-2", "0.148", "0.250", "1.7e-3", "3.6e-3", "-1.2e-3", "-3e-3", "-6.4e-3", "2.1e-3"},
    {"0.07", "0.15", "0.25", "-3.10e-17", "-6.66e-17", "2.22e-17", "-1.55e-17", "-3.33e-17", "1.11e-17"}};
// App. B (B14): β (degrees) | β̇ (rad/s) | β̈ (rad/s²), as printed.
const char* const kAngular[11][9] = {
    {"0", "0", "0", "0", "0", "0", "0", "0", "0"},
    {"0.128", "0.256", "0.042", "0.006", "0.012", "0.002", "0.011", "0.022", "0.003"},
    {"0.868", "1.737", "0.289", "0.020", "0.040", "0.006", "0.015", "0.030", "0.005"},
    {"2.446", "4.892", "0.815", "0.034", "0.069", "0.011", "0.013", "0.026", "0.004"},
    {"4.761", "9.523", "1.587", "0.045", "0.090", "0.015", "0.007", "0.015", "0.002"},
    {"7.5", "15", "2.5", "0.049", "0.098", "0.016", "0", "0", "0"},
    {"10.238", "20.476", "3.412", "0.045", "0.090", "0.015", "-0.007", "-0.015", "-0.002"},
    {"12.553", "25.107", "4.184", "0.034", "0.069", "0.011", "-0.013", "-0.026", "-0.004"},
    {"14.131", "28.262", "4.710", "0.020", "0.040", "0.006", "-0.015", "-0.030", "-0.005"},
    {"14.871", "29.743", "4.957", "0.006", "0.012", "0.002", "-0.011", "-0.022", "-0.003"},
    {"15", "30", "5", "0", "0", "0", "0", "0", "0"}};

// One unit in the last printed digit: "0.5e-3" → 1e-4, "0.299" → 1e-3, "4e-3" → 1e-3.
double lastDigitUnit(const std::string& printed) {
  const auto e = printed.find('e');
  const std::string mantissa = printed.substr(0, e);
  const int exponent = e == std::string::npos ? 0 : std::stoi(printed.substr(e + 1));
  const auto dot = mantissa.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  return std::pow(10.0, exponent - decimals);
}

// The rus6.md §8 rule: the tables truncate.
bool matchesPrinted(double exact, const std::string& printed) {
  const double p = std::stod(printed);
  if (std::abs(p) < 1e-15) return std::abs(exact) < 1e-12;  // printed 0 or floating-point noise
  if ((exact > 0) != (p > 0)) return false;
  // The exact value minus the printed one lies in [0, one unit); −1e-12 admits the round-off of
  // computing in radians and converting to degrees (e.g. 7.5° comes back as 7.4999999999999991).
  const double excess = std::abs(exact) - std::abs(p);
  return excess >= -1e-12 && excess < lastDigitUnit(printed);
}

// Exact values of a table row: 9 numbers per time, in the table's units.
std::vector<double> exactRow(int t, bool angular) {
  const auto point = thesisTrajectory().at(t);
  const int o = angular ? 3 : 0;
  const double scale = angular ? 180.0 / M_PI : 1.0;  // β printed in degrees, its rates in rad
  std::vector<double> row;
  for (int k = 0; k < 3; ++k) row.push_back(point.position[o + k] * scale);
  for (int k = 0; k < 3; ++k) row.push_back(point.velocity[o + k]);
  for (int k = 0; k < 3; ++k) row.push_back(point.acceleration[o + k]);
  return row;
}

TEST(Rus6Trajectory, AppendixBTablesUnderTheTruncationRuleWithOneTypo) {
  std::vector<std::string> failures;
  for (int t = 0; t <= 10; ++t)
    for (int table = 0; table < 2; ++table) {
      const std::vector<double> exact = exactRow(t, table == 1);
      for (int k = 0; k < 9; ++k) {
        const char* printed = table == 0 ? kLinear[t][k] : kAngular[t][k];
        if (!matchesPrinted(exact[k], printed)) {
          std::ostringstream os;
          os << (table == 0 ? "B13" : "B14") << " t=" << t << " column " << k;
          failures.push_back(os.str());
        }
      }
    }
  // Exactly one entry fails as printed: ẍ(1 s) = 3.4e-3 (erratum T11).
  std::string all;
  for (const std::string& f : failures) all += f + "; ";
  ASSERT_EQ(failures.size(), 1u) << all;
  EXPECT_EQ(failures.front(), "B13 t=1 column 6");
  const double xdd1 = exactRow(1, false)[6];
  EXPECT_TRUE(matchesPrinted(xdd1, "3.02e-3"));
  EXPECT_NEAR(xdd1, 0.07 * 0.0432, 1e-15);  // exact: 0.07 · (60/10³ − 180/10⁴ + 120/10⁵); round-off only
}

TEST(Rus6Trajectory, EndValuesAndMidpoint) {
  const auto traj = thesisTrajectory();
  const Eigen::Vector3d span = (mechsim::rus6::thesisEndPose() - mechsim::rus6::thesisStartPose()).head<3>();
  EXPECT_EQ(std::floor(span.norm() * 1e6) / 1e6, 0.172916);  // six decimals, truncated as the thesis prints
  for (double t : {0.0, 10.0}) {
    const auto p = traj.at(t);
    // The quintic's rates vanish exactly at both ends (the profile returns exact zeros there).
    EXPECT_EQ(p.velocity.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(p.acceleration.cwiseAbs().maxCoeff(), 0.0);
  }
  const auto mid = traj.at(5.0);
  const double deg = M_PI / 180.0;
  const double expected[6] = {0.035, 0.075, 0.275, 7.5 * deg, 15 * deg, 2.5 * deg};  // s(5) = 1/2 exactly
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(mid.position[k], expected[k], 1e-15) << k;  // round-off only
}

TEST(Rus6Trajectory, WorldTwistMatchesFiniteDifferencesOfTheOrientation) {
  const auto traj = thesisTrajectory();
  const double h = 1e-5;
  for (int step = 1; step < 100; ++step) {  // every 0.1 s inside (0, t_f): the profile is clamped outside
    const double t = 0.1 * step;
    auto Q = [&](double s) { return mechsim::core::zyzToMatrix(traj.at(s).position.tail<3>()); };
    // ω from the skew part of Q̇ Qᵀ.
    const Eigen::Matrix3d W = (Q(t + h) - Q(t - h)) / (2 * h) * Q(t).transpose();
    const Eigen::Vector3d omegaFd(W(2, 1), W(0, 2), W(1, 0));
    const auto p = traj.at(t);
    // Central difference, h = 1e-5: truncation ~h²|ω'''| ≪ 1e-9, round-off ~1e-16/h ~1e-11.
    EXPECT_LT((p.angularVelocity - omegaFd).norm(), 1e-9) << t;
    const Eigen::Vector3d alphaFd = (traj.at(t + h).angularVelocity - traj.at(t - h).angularVelocity) / (2 * h);
    EXPECT_LT((p.angularAcceleration - alphaFd).norm(), 1e-9) << t;
  }
}

}  // namespace
