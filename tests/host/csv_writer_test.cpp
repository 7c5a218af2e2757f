// CsvWriter's number text against printf's %.17g (the format it promises), for the values a run can
// produce: signed zero, subnormals, the extremes, non-finite values; and a row far wider than
// stdio's buffer arriving whole.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "host_test_support.hpp"
#include "mechsim/host/csv_writer.hpp"

namespace mechsim::host {
namespace {

std::string printfRow(double time, const std::vector<double>& values) {
  char number[64];
  std::snprintf(number, sizeof number, "%.17g", time);
  std::string row = number;
  for (double v : values) {
    std::snprintf(number, sizeof number, ",%.17g", v);
    row += number;
  }
  return row;
}

TEST(CsvWriter, NumbersAreThoseOfPrintfSeventeenDigits) {
  using limits = std::numeric_limits<double>;
  const std::vector<double> values = {0.0, -0.0, 1.0, -1.0 / 3.0, 0.1, 1e-5, 123456789012345678.0, 2.5e-308,
                                      limits::denorm_min(), limits::min(), limits::max(), -limits::max(),
                                      limits::epsilon(), limits::infinity(), -limits::infinity(), std::nan(""),
                                      -std::nan(""), 9.8765432109876543e100, 0.30000000000000004};
  const auto csv = test::scratchDir() / "numbers.csv";
  {
    CsvWriter writer(csv);
    writer.begin(std::vector<std::string>(values.size(), "v [1]"));
    writer.row(0.001, values);
  }
  const auto lines = test::readLines(csv);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1], printfRow(0.001, values));
}

// 2000 columns (over 40 kB per row) are written whole: every line has them all.
TEST(CsvWriter, WideRowsArriveWhole) {
  std::vector<double> values(2000);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = -1.0 / (3.0 + static_cast<double>(i));
  const auto csv = test::scratchDir() / "wide.csv";
  {
    CsvWriter writer(csv);
    writer.begin(std::vector<std::string>(values.size(), "v [1]"));
    for (int k = 0; k < 3; ++k) writer.row(0.001 * k, values);
  }
  const auto lines = test::readLines(csv);
  ASSERT_EQ(lines.size(), 4u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(lines[static_cast<std::size_t>(k) + 1], printfRow(0.001 * k, values));
}

}  // namespace
}  // namespace mechsim::host
