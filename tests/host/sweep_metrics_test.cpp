// Sweep metrics against values worked out by hand, for a variable and for a port.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mechsim/host/error.hpp"
#include "mechsim/host/sweep_metrics.hpp"

namespace mechsim::host::test {
namespace {

// x = 1, -3, 2 at t = 0, 1, 3 (an uneven step, so the trapezoid weights differ).
const std::vector<double> kTime = {0, 1, 3};
const std::vector<double> kX = {1, -3, 2};

TEST(SweepMetrics, VariableByHand) {
  EXPECT_EQ(metricValue(MetricKind::max, kTime, {kX}), 2.0);
  EXPECT_EQ(metricValue(MetricKind::min, kTime, {kX}), -3.0);
  EXPECT_EQ(metricValue(MetricKind::max_abs, kTime, {kX}), 3.0);
  EXPECT_EQ(metricValue(MetricKind::final, kTime, {kX}), 2.0);
  // integral: 1 * (1 - 3) / 2 + 2 * (-3 + 2) / 2 = -1 - 1 = -2; mean -2 / 3.
  EXPECT_EQ(metricValue(MetricKind::integral, kTime, {kX}), -2.0);
  EXPECT_DOUBLE_EQ(metricValue(MetricKind::mean, kTime, {kX}), -2.0 / 3.0);
  // integral of x^2: 1 * (1 + 9) / 2 + 2 * (9 + 4) / 2 = 5 + 13 = 18; rms sqrt(18 / 3) = sqrt(6).
  EXPECT_DOUBLE_EQ(metricValue(MetricKind::rms, kTime, {kX}), std::sqrt(6.0));
}

TEST(SweepMetrics, PortReducedOverItsElements) {
  // Element 2: y = -4, 0, 1. Its max 1, min -4, max_abs 4, final 1, integral -2 + 1 = -1, mean -1/3,
  // integral of y^2 = 8 + 1 = 9, rms sqrt(3).
  const std::vector<double> y = {-4, 0, 1};
  EXPECT_EQ(metricValue(MetricKind::max, kTime, {kX, y}), 2.0);
  EXPECT_EQ(metricValue(MetricKind::min, kTime, {kX, y}), -4.0);
  EXPECT_EQ(metricValue(MetricKind::max_abs, kTime, {kX, y}), 4.0);
  EXPECT_EQ(metricValue(MetricKind::final, kTime, {kX, y}), 2.0);        // |2| > |1|
  EXPECT_EQ(metricValue(MetricKind::final, kTime, {kX, {0, 0, -5}}), -5.0);  // the sign kept
  EXPECT_EQ(metricValue(MetricKind::integral, kTime, {kX, y}), -3.0);    // -2 + -1
  EXPECT_DOUBLE_EQ(metricValue(MetricKind::mean, kTime, {kX, y}), -0.5);  // (-2/3 - 1/3) / 2
  EXPECT_DOUBLE_EQ(metricValue(MetricKind::rms, kTime, {kX, y}), std::sqrt(6.0));  // max(sqrt 6, sqrt 3)
}

TEST(SweepMetrics, NanPropagatesAndShortSeriesAreRefused) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(metricValue(MetricKind::max, kTime, {{1, nan, 2}})));
  EXPECT_THROW(metricValue(MetricKind::max, {0}, {{1}}), HostError);
  EXPECT_THROW(metricValue(MetricKind::max, kTime, {{1, 2}}), HostError);
}

}  // namespace
}  // namespace mechsim::host::test
