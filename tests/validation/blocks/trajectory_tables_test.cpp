// trajectory.quintic, driven through its Component interface, reproduces the Appendix B tables of
// the RUS thesis ((B13) linear, (B14) angular) at t = 0..10 s to the printed digits.
//
// The thesis truncates, it does not round (rus6.md §8): x(1) = 5.99e-4 is printed 0.5e-3. An
// exact value x matches a printed p when sign(x) = sign(p) and 0 ≤ |x| − |p| < one unit in p's last
// printed digit; a printed 0 and the thesis's floating-point noise (|p| < 1e-15) match |x| < 1e-12.
// The lower bound allows 1e-12 |p| of rounding for entries the thesis prints exactly (7.5°, 0.07).
// One entry is a typo (erratum T11): ẍ(1 s) is printed 3.4e-3; the exact value is 3.024e-3.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "thesis_trajectory.hpp"

namespace mechsim::test {
namespace {

// rus6.md §8, verbatim (the thesis writes a^{-k} for a×10^{-k}; here `ae-k`). `*` marks the typo.
constexpr const char* kLinearTable = R"(
0 | 0        0        0.3   | 0         0         0         | 0          0          0
1 | 0.5e-3   1.2e-3   0.299 | 1.7e-3    3.6e-3   -1.2e-3    | 3.4e-3*    6.4e-3    -2.1e-3
2 | 0.4e-2   8.6e-3   0.297 | 5.3e-3    1.15e-2  -3.8e-3    | 4e-3       8.6e-3    -2.8e-3
3 | 1.14e-2  2.44e-2  0.291 | 9.2e-3    1.98e-2  -6.6e-3    | 3.5e-3     7.5e-3    -2.5e-3
4 | 2.22e-2  4.76e-2  0.284 | 1.2e-2    2.59e-2  -8.6e-3    | 2e-3       4.3e-3    -1.4e-3
5 | 3.5e-2   7.5e-2   0.275 | 1.31e-2   2.81e-2  -9.3e-3    | -5.82e-18  -1.24e-17  4.16e-18
6 | 4.77e-2  0.102    0.265 | 1.20e-2   2.59e-2  -8.6e-3    | -2e-3     -4.3e-3     1.4e-3
7 | 5.85e-2  0.125    0.258 | 9.2e-3    1.98e-2  -6.6e-3    | -3.5e-3   -7.5e-3     2.5e-3
8 | 6.59e-2  0.141    0.252 | 5.3e-3    1.15e-2  -3.8e-3    | -4e-3     -8.6e-3     2.8e-3
9 | 6.94e-2  0.148    0.250 | 1.7e-3    3.6e-3   -1.2e-3    | -3e-3     -6.4e-3     2.1e-3
10| 0.07     0.15     0.25  | -3.10e-17 -6.66e-17 2.22e-17  | -1.55e-17 -3.33e-17   1.11e-17
)";
const std::vector<std::string> kLinearColumns = {"position.x",     "position.y",     "position.z",
                                                 "velocity.x",     "velocity.y",     "velocity.z",
                                                 "acceleration.x", "acceleration.y", "acceleration.z"};

// (B14): β in degrees, β̇ in rad/s, β̈ in rad/s²; (ψ, θ, φ) are the Z-Y-Z angles (α, β, γ).
constexpr const char* kAngularTable = R"(
0 | 0       0       0     | 0     0      0     | 0      0       0
1 | 0.128   0.256   0.042 | 0.006 0.012  0.002 | 0.011  0.022   0.003
2 | 0.868   1.737   0.289 | 0.020 0.040  0.006 | 0.015  0.030   0.005
3 | 2.446   4.892   0.815 | 0.034 0.069  0.011 | 0.013  0.026   0.004
4 | 4.761   9.523   1.587 | 0.045 0.090  0.015 | 0.007  0.015   0.002
5 | 7.5     15      2.5   | 0.049 0.098  0.016 | 0      0       0
6 | 10.238  20.476  3.412 | 0.045 0.090  0.015 | -0.007 -0.015  -0.002
7 | 12.553  25.107  4.184 | 0.034 0.069  0.011 | -0.013 -0.026  -0.004
8 | 14.131  28.262  4.710 | 0.020 0.040  0.006 | -0.015 -0.030  -0.005
9 | 14.871  29.743  4.957 | 0.006 0.012  0.002 | -0.011 -0.022  -0.003
10| 15      30      5     | 0     0      0     | 0      0       0
)";
const std::vector<std::string> kAngularColumns = {
    "position.alpha",     "position.beta",     "position.gamma",     "velocity.alpha",    "velocity.beta",
    "velocity.gamma",     "acceleration.alpha", "acceleration.beta", "acceleration.gamma"};

struct Printed {
  std::string text;
  double value = 0.0;
  double lastDigit = 0.0;  // one unit in the last printed digit
  bool markedTypo = false;
};

Printed parsePrinted(std::string text) {
  Printed p;
  p.markedTypo = !text.empty() && text.back() == '*';
  if (p.markedTypo) text.pop_back();
  p.text = text;
  p.value = std::stod(text);
  const auto e = text.find('e');
  const std::string mantissa = text.substr(0, e);
  const auto dot = mantissa.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  const int exponent = e == std::string::npos ? 0 : std::stoi(text.substr(e + 1));
  p.lastDigit = std::pow(10.0, exponent - decimals);
  return p;
}

struct Row {
  double t;
  std::vector<Printed> entries;
};

std::vector<Row> parseTable(const char* table) {
  std::vector<Row> rows;
  std::istringstream lines(table);
  for (std::string line; std::getline(lines, line);) {
    for (char& ch : line)
      if (ch == '|') ch = ' ';
    std::istringstream tokens(line);
    Row row;
    if (!(tokens >> row.t)) continue;  // blank line
    for (std::string token; tokens >> token;) row.entries.push_back(parsePrinted(token));
    rows.push_back(row);
  }
  return rows;
}

bool matchesTruncated(const Printed& p, double exact) {
  if (std::abs(p.value) < 1e-15) return std::abs(exact) < 1e-12;  // printed 0 or thesis noise
  if (std::signbit(exact) != std::signbit(p.value)) return false;
  const double excess = std::abs(exact) - std::abs(p.value);
  return excess >= -1e-12 * std::abs(p.value) && excess < p.lastDigit;
}

// Outputs of the thesis trajectory at t = 0, 1, ..., 10 s, one vector per time, in `columns` order.
std::vector<std::vector<double>> sampleEverySecond(const std::vector<std::string>& columns) {
  auto trajectory = makeThesisTrajectory();
  std::vector<std::vector<double>> samples;
  for (int t = 0; t <= 10; ++t) {
    if (t > 0) {
      EXPECT_EQ(trajectory->doStep(t - 1.0, 1.0), Status::ok) << trajectory->lastMessage();
    }
    std::vector<double> values;
    for (const auto& name : columns) values.push_back(get(*trajectory, name));
    samples.push_back(values);
  }
  return samples;
}

// Every entry that matches; the non-matching ones are returned as "t, column".
std::vector<std::string> compareTable(const char* table, const std::vector<std::string>& columns,
                                      const std::vector<double>& scale, int& matched) {
  const std::vector<Row> rows = parseTable(table);
  const auto samples = sampleEverySecond(columns);
  EXPECT_EQ(rows.size(), samples.size());
  std::vector<std::string> mismatches;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    EXPECT_EQ(rows[r].t, static_cast<double>(r));
    EXPECT_EQ(rows[r].entries.size(), columns.size()) << "row t = " << rows[r].t;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const Printed& p = rows[r].entries[c];
      const double exact = samples[r][c] * scale[c];
      if (matchesTruncated(p, exact)) {
        ++matched;
        EXPECT_FALSE(p.markedTypo) << "t = " << r << " s, " << columns[c] << " is marked as a typo but matches";
      } else {
        std::ostringstream os;
        os.precision(12);
        os << "t = " << r << " s, " << columns[c] << ": printed " << p.text << ", exact " << exact;
        mismatches.push_back(os.str());
        EXPECT_TRUE(p.markedTypo) << os.str();
      }
    }
  }
  return mismatches;
}

TEST(TrajectoryTables, LinearTableB13MatchesExceptTheMarkedTypo) {
  int matched = 0;
  const auto mismatches = compareTable(kLinearTable, kLinearColumns, std::vector<double>(9, 1.0), matched);
  EXPECT_EQ(matched, 98);
  ASSERT_EQ(mismatches.size(), 1u);
  EXPECT_NE(mismatches[0].find("t = 1 s, acceleration.x: printed 3.4e-3"), std::string::npos) << mismatches[0];
}

TEST(TrajectoryTables, AngularTableB14Matches) {
  int matched = 0;
  // Angles are printed in degrees, rates in rad/s and rad/s².
  const std::vector<double> scale = {1 / kDegree, 1 / kDegree, 1 / kDegree, 1, 1, 1, 1, 1, 1};
  const auto mismatches = compareTable(kAngularTable, kAngularColumns, scale, matched);
  EXPECT_EQ(matched, 99);
  EXPECT_TRUE(mismatches.empty()) << mismatches.front();
}

TEST(TrajectoryTables, ErratumT11AccelerationAtOneSecond) {
  auto trajectory = makeThesisTrajectory();
  ASSERT_EQ(trajectory->doStep(0.0, 1.0), Status::ok) << trajectory->lastMessage();
  const double xdd = get(*trajectory, "acceleration.x");
  // Exact: Δx · s''(0.1)/t_f² = 0.07 · 60 · 0.1 (1 − 0.3 + 0.02) / 100 = 0.07 · 0.0432; 1e-15 is a few ulp.
  EXPECT_NEAR(xdd, 0.07 * 0.0432, 1e-15);
  EXPECT_FALSE(matchesTruncated(parsePrinted("3.4e-3"), xdd)) << "as printed in the thesis";
  EXPECT_TRUE(matchesTruncated(parsePrinted("3.02e-3"), xdd)) << "corrected";
}

TEST(TrajectoryTables, ThesisCheckValues) {
  auto trajectory = makeThesisTrajectory();
  const std::vector<double> start = getPort(*trajectory, "position");
  // V and A vanish exactly at both ends (the profile clamps).
  for (const char* port : {"velocity", "acceleration"})
    for (double value : getPort(*trajectory, port)) EXPECT_EQ(value, 0.0) << port << " at 0 s";
  ASSERT_EQ(trajectory->doStep(0.0, 5.0), Status::ok);
  const std::vector<double> mid = getPort(*trajectory, "position");
  // R_p(5) = (0.035, 0.075, 0.275) m and β(5) = (7.5°, 15°, 2.5°): s(½) = ½ exactly, so 1e-15 only
  // covers the rounding of p_i + ½ (p_f − p_i).
  const std::vector<double> expectedMid = {0.035, 0.075, 0.275, 7.5 * kDegree, 15.0 * kDegree, 2.5 * kDegree};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(mid[k], expectedMid[k], 1e-15) << k;
  ASSERT_EQ(trajectory->doStep(5.0, 5.0), Status::ok);
  const std::vector<double> end = getPort(*trajectory, "position");
  for (const char* port : {"velocity", "acceleration"})
    for (double value : getPort(*trajectory, port)) EXPECT_EQ(value, 0.0) << port << " at 10 s";
  // ‖p_f − p_i‖ = 0.172916 m as printed (six decimals, truncated).
  const double distance = std::hypot(end[0] - start[0], end[1] - start[1], end[2] - start[2]);
  EXPECT_TRUE(matchesTruncated(parsePrinted("0.172916"), distance)) << distance;
}

}  // namespace
}  // namespace mechsim::test
