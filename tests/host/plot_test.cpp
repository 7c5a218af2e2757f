// Plot planning: columns grouped by component and unit, axis labels with units, and a script that
// gnuplot runs to real PNG files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "host_test_support.hpp"
#include "mechsim/host/error.hpp"
#include "mechsim/host/plot.hpp"

namespace mechsim::host::test {
namespace {

using ::testing::HasSubstr;

TEST(Plot, ColumnsAreGroupedByComponentAndUnit) {
  const fs::path csv = writeFile(scratchDir() / "r.csv",
                                 "time [s],a.x [m],a.theta [rad],b.x [m],a.y [m]\n0,1,2,3,4\n1,1,2,3,4\n");
  const auto figures = planFigures(readResultColumns(csv), csv, "out");
  ASSERT_EQ(figures.size(), 3u);
  EXPECT_EQ(figures[0].component, "a");
  EXPECT_EQ(figures[0].unit, "m");
  ASSERT_EQ(figures[0].columns.size(), 2u);
  EXPECT_EQ(figures[0].columns[0].index, 2u);  // gnuplot columns: time is 1
  EXPECT_EQ(figures[0].columns[1].index, 5u);
  EXPECT_EQ(figures[1].unit, "rad");
  EXPECT_EQ(figures[2].component, "b");
  EXPECT_EQ(figures[0].png, fs::path("out") / "r_a_m.png");

  const std::string script = gnuplotScript(csv, figures);
  EXPECT_THAT(script, HasSubstr("set xlabel 'time [s]'"));
  EXPECT_THAT(script, HasSubstr("set ylabel 'a [rad]'"));
  EXPECT_THAT(script, HasSubstr("using 1:5 with lines title 'a.y'"));
}

TEST(Plot, ColumnsWithoutAFiniteValueAreLeftOut) {
  // b.rate is NaN throughout (e.g. Z-Y-Z rates at gimbal lock); a.x is NaN only in its first row.
  const fs::path csv = writeFile(scratchDir() / "r.csv", "time [s],a.x [m],b.rate [rad/s],b.x [m]\n0,nan,nan,1\n1,2,nan,3\n");
  const auto columns = readResultColumns(csv);
  ASSERT_EQ(columns.size(), 3u);
  EXPECT_TRUE(columns[0].hasFiniteValue);
  EXPECT_FALSE(columns[1].hasFiniteValue);
  const auto figures = planFigures(columns, csv, "out");
  ASSERT_EQ(figures.size(), 2u);  // a [m] and b [m]; b [rad/s] would have no point
  EXPECT_EQ(figures[1].columns.size(), 1u);
  EXPECT_EQ(figures[1].columns[0].name, "b.x");
}

TEST(Plot, TextColumnsAreLeftOutAndQuotedCommasSplitNothing) {
  // a.mode is an Enumeration written as its item name, a.label a String holding a comma and a quote.
  const fs::path csv = writeFile(scratchDir() / "t.csv",
                                 "time [s],a.mode [1],a.label [1],a.x [m]\n"
                                 "0,fast,\"say \"\"hi\"\", twice\",1\n1,slow,plain,2\n");
  const auto columns = readResultColumns(csv);
  ASSERT_EQ(columns.size(), 3u);
  EXPECT_FALSE(columns[0].hasFiniteValue);
  EXPECT_FALSE(columns[1].hasFiniteValue);
  EXPECT_TRUE(columns[2].hasFiniteValue);
  const auto figures = planFigures(columns, csv, "out");
  ASSERT_EQ(figures.size(), 1u);
  ASSERT_EQ(figures[0].columns.size(), 1u);
  EXPECT_EQ(figures[0].columns[0].name, "a.x");
  EXPECT_EQ(figures[0].columns[0].index, 4u);  // gnuplot reads a quoted field as one
}

TEST(Plot, FileThatIsNoResultsFileIsRefused) {
  const fs::path csv = writeFile(scratchDir() / "r.csv", "t,x\n0,1\n");
  try {
    readResultColumns(csv);
    FAIL() << "accepted";
  } catch (const HostError& e) {
    EXPECT_THAT(e.what(), HasSubstr("r.csv:1: not a mechsim results file"));
  }
}

}  // namespace
}  // namespace mechsim::host::test
