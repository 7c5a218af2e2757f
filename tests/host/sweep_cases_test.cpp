// Case expansion of a sweep: grid axes (values, linspace, logspace, a cases CSV) in a Cartesian
// product with the random samples, against values worked out by hand, and the random draws against
// the engine output the C++ standard fixes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "host_test_support.hpp"
#include "mechsim/host/sweep.hpp"

namespace mechsim::host::test {
namespace {

Sweep sweepOf(const std::string& vary, const std::string& extra = "", const fs::path& file = "s.yaml") {
  return parseSweep("scenario: b.yaml\nvary:\n" + vary + extra + "metrics: [{name: m, max: g.y0}]\n", file);
}

TEST(SweepCases, GridIsACartesianProductFirstAxisSlowest) {
  const Sweep s = sweepOf("  - {set: a.x, values: [1, 2]}\n  - {set: a.y, linspace: [10, 40, 4]}\n");
  const std::vector<SweepCase> cases = expandCases(s);
  ASSERT_EQ(cases.size(), 8u);
  // (1,10) (1,20) (1,30) (1,40) (2,10) ...: linspace steps of (40 - 10) / 3 = 10, exact in binary.
  for (std::size_t k = 0; k < 8; ++k) {
    EXPECT_EQ(cases[k].id, k);
    EXPECT_EQ(cases[k].values, (std::vector<double>{1.0 + static_cast<double>(k / 4), 10.0 * static_cast<double>(k % 4 + 1)}));
  }
  EXPECT_EQ(caseAssignments(s, cases[5]), (std::vector<std::string>{"a.x=2", "a.y=20"}));
}

TEST(SweepCases, LinspaceEndsExactlyAndLogspaceIsGeometric) {
  // 0.1 * 3 is not 0.3 in binary: the last point is the given end, not first + 3 * step.
  const std::vector<SweepCase> lin = expandCases(sweepOf("  - {set: a.x, linspace: [0, 0.3, 4]}\n"));
  ASSERT_EQ(lin.size(), 4u);
  EXPECT_EQ(lin[3].values[0], 0.3);
  EXPECT_DOUBLE_EQ(lin[1].values[0], 0.1);
  // 100 * 8^(k/3) = 100, 200, 400, 800 exactly (rounded to 15 digits: pow alone gives 399.99999999999994),
  // and 1, sqrt(10), 10 to 15 digits.
  const std::vector<SweepCase> log = expandCases(sweepOf("  - {set: a.x, logspace: [100, 800, 4]}\n"));
  ASSERT_EQ(log.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(log[k].values[0], 100.0 * std::pow(2.0, static_cast<double>(k)));
  const std::vector<SweepCase> decade = expandCases(sweepOf("  - {set: a.x, logspace: [1, 10, 3]}\n"));
  ASSERT_EQ(decade.size(), 3u);
  EXPECT_NEAR(decade[1].values[0], std::sqrt(10.0), 1e-14);
}

TEST(SweepCases, CasesFileRowsAreOneAxis) {
  const fs::path dir = scratchDir();
  writeFile(dir / "c.csv", "a.x, a.y_deg\n1, 2\n\n3,4.5\n");
  const Sweep s = sweepOf("  - {cases: c.csv}\n  - {set: b.k, values: [7, 8]}\n", "", dir / "s.yaml");
  EXPECT_EQ(sweepParameters(s), (std::vector<std::string>{"a.x", "a.y_deg", "b.k"}));
  const std::vector<SweepCase> cases = expandCases(s);
  ASSERT_EQ(cases.size(), 4u);
  EXPECT_EQ(cases[0].values, (std::vector<double>{1, 2, 7}));
  EXPECT_EQ(cases[1].values, (std::vector<double>{1, 2, 8}));
  EXPECT_EQ(cases[3].values, (std::vector<double>{3, 4.5, 8}));
}

// The 10000th output of a default-seeded (5489) std::mt19937_64 is 9981545732273789042 (C++
// standard [rand.predef]); a uniform draw is its top 53 bits times 2^-53, scaled to [low, high).
TEST(SweepCases, UniformDrawsAreTheStandardEnginesBits) {
  const Sweep s = sweepOf("  - {set: a.x, uniform: [-1, 3]}\n", "samples: 10000\nseed: 5489\n");
  const std::vector<SweepCase> cases = expandCases(s);
  ASSERT_EQ(cases.size(), 10000u);
  const double u = static_cast<double>(9981545732273789042ull >> 11) * 0x1.0p-53;
  EXPECT_EQ(cases[9999].values[0], -1.0 + 4.0 * u);
  for (const auto& c : cases) {
    EXPECT_GE(c.values[0], -1.0);
    EXPECT_LT(c.values[0], 3.0);
  }
}

TEST(SweepCases, SamplesCrossTheGridAndDependOnlyOnTheSeed) {
  const std::string vary = "  - {set: a.x, values: [1, 2, 3]}\n  - {set: a.y, normal: [5, 2]}\n  - {set: a.z, uniform: [0, 1]}\n";
  const std::vector<SweepCase> one = expandCases(sweepOf(vary, "samples: 4\nseed: 11\n"));
  ASSERT_EQ(one.size(), 12u);
  for (std::size_t k = 0; k < 12; ++k) {
    EXPECT_EQ(one[k].values[0], static_cast<double>(k / 4 + 1));
    EXPECT_EQ(one[k].values[1], one[k % 4].values[1]);  // the same 4 samples at every grid point
    EXPECT_EQ(one[k].values[2], one[k % 4].values[2]);
  }
  EXPECT_EQ(expandCases(sweepOf(vary, "samples: 4\nseed: 11\n"))[7].values, one[7].values);
  EXPECT_NE(expandCases(sweepOf(vary, "samples: 4\nseed: 12\n"))[7].values, one[7].values);
}

// The normal axis's sample mean and standard deviation: with n = 20000 draws, the sample mean of
// N(5, 2^2) is within 4 sigma/sqrt(n) = 0.057 of 5 and the sd within 4 sigma/sqrt(2n) = 0.04 of 2
// (each fails with probability < 1e-4 for a correct sampler; the draws are fixed by the seed).
TEST(SweepCases, NormalDrawsHaveTheGivenMeanAndSd) {
  const std::vector<SweepCase> cases = expandCases(sweepOf("  - {set: a.y, normal: [5, 2]}\n", "samples: 20000\nseed: 3\n"));
  double sum = 0.0, squares = 0.0;
  for (const auto& c : cases) sum += c.values[0];
  const double mean = sum / 20000.0;
  for (const auto& c : cases) squares += (c.values[0] - mean) * (c.values[0] - mean);
  EXPECT_NEAR(mean, 5.0, 0.057);
  EXPECT_NEAR(std::sqrt(squares / 19999.0), 2.0, 0.04);
}

// A disc axis draws points uniformly in area: all within the radius, the share inside half the
// radius 1/4 (n = 20000: within 4 sqrt(p (1 - p) / n) = 0.0123), the mean at the centre (each
// coordinate's sd is R / 2, so within 4 (R / 2) / sqrt(n) = 0.0141 R), and the engine's first two
// draws give the first point: radius R sqrt(u1), angle 2 pi u2.
TEST(SweepCases, DiscDrawsAreUniformInArea) {
  const std::vector<SweepCase> cases =
      expandCases(sweepOf("  - {set: [p.x, p.y], disc: [1, -2, 0.5]}\n", "samples: 20000\nseed: 7\n"));
  ASSERT_EQ(cases.size(), 20000u);
  std::mt19937_64 engine(7);
  const double u1 = static_cast<double>(engine() >> 11) * 0x1.0p-53, u2 = static_cast<double>(engine() >> 11) * 0x1.0p-53;
  EXPECT_EQ(cases[0].values, (std::vector<double>{1 + 0.5 * std::sqrt(u1) * std::cos(2 * M_PI * u2),
                                                 -2 + 0.5 * std::sqrt(u1) * std::sin(2 * M_PI * u2)}));
  double inner = 0, x = 0, y = 0;
  for (const auto& c : cases) {
    const double r = std::hypot(c.values[0] - 1, c.values[1] + 2);
    EXPECT_LE(r, 0.5);
    inner += r < 0.25;
    x += c.values[0];
    y += c.values[1];
  }
  EXPECT_NEAR(inner / 20000, 0.25, 0.0123);
  EXPECT_NEAR(x / 20000, 1.0, 0.0141 * 0.5);
  EXPECT_NEAR(y / 20000, -2.0, 0.0141 * 0.5);
}

}  // namespace
}  // namespace mechsim::host::test
