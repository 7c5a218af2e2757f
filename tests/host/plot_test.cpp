// Plot planning: a figure per port with a panel per unit, columns outside ports grouped by component
// and unit, axis labels with units, the HTML page's inlined images, and the figures of a sweep
// (lines per value of a second parameter, heat maps on a grid and over scattered cases).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "host_test_support.hpp"
#include "mechsim/host/error.hpp"
#include "mechsim/host/plot.hpp"
#include "mechsim/host/sweep_plot.hpp"

namespace mechsim::host::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(Plot, WithoutPortsColumnsAreGroupedByComponentAndUnit) {
  const fs::path csv = writeFile(scratchDir() / "r.csv",
                                 "time [s],a.x [m],a.theta [rad],b.x [m],a.y [m]\n0,1,2,3,4\n1,1,2,3,4\n");
  const auto figures = planFigures(readResultColumns(csv), {}, csv, "out");
  ASSERT_EQ(figures.size(), 3u);
  EXPECT_EQ(figures[0].title, "a [m]");
  ASSERT_EQ(figures[0].panels.size(), 1u);
  ASSERT_EQ(figures[0].panels[0].columns.size(), 2u);
  EXPECT_EQ(figures[0].panels[0].columns[0].index, 2u);  // gnuplot columns: time is 1
  EXPECT_EQ(figures[0].panels[0].columns[1].index, 5u);
  EXPECT_EQ(figures[1].title, "a [rad]");
  EXPECT_EQ(figures[2].title, "b [m]");
  EXPECT_EQ(figures[0].image, fs::path("out") / "r_a_m.png");

  const std::string script = gnuplotScript(csv, figures);
  EXPECT_THAT(script, HasSubstr("set xlabel 'time [s]'"));
  EXPECT_THAT(script, HasSubstr("set multiplot layout 1,1 title 'a [rad]'"));
  EXPECT_THAT(script, HasSubstr("set ylabel '[rad]'"));
  EXPECT_THAT(script, HasSubstr("using 1:5 with lines title 'a.y'"));
}

TEST(Plot, APortIsOneFigureWithAPanelPerUnit) {
  // a.pose = x, y, theta (a pose: m and rad); a.r belongs to no port; b.v to port b.twist.
  const fs::path csv = writeFile(scratchDir() / "run.csv",
                                 "time [s],a.x [m],a.theta [rad],a.r [m],a.y [m],b.v [m/s]\n0,1,2,3,4,5\n1,1,2,3,4,5\n");
  const PortOfVariable ports{{"a.x", "a.pose"}, {"a.y", "a.pose"}, {"a.theta", "a.pose"}, {"b.v", "b.twist"}};
  const auto figures = planFigures(readResultColumns(csv), ports, csv, "out");
  ASSERT_EQ(figures.size(), 3u);
  EXPECT_EQ(figures[0].title, "a.pose");
  EXPECT_EQ(figures[0].image, fs::path("out") / "run_a_pose.png");
  ASSERT_EQ(figures[0].panels.size(), 2u);
  EXPECT_EQ(figures[0].panels[0].unit, "m");
  ASSERT_EQ(figures[0].panels[0].columns.size(), 2u);
  EXPECT_EQ(figures[0].panels[0].columns[1].name, "a.y");
  EXPECT_EQ(figures[0].panels[1].unit, "rad");
  EXPECT_EQ(figures[1].title, "a [m]");  // a.r, outside any port
  EXPECT_EQ(figures[2].title, "b.twist");

  const std::string script = gnuplotScript(csv, figures);
  EXPECT_THAT(script, HasSubstr("set terminal pngcairo size 1000,620"));  // a title and two panels
  EXPECT_THAT(script, HasSubstr("set multiplot layout 2,1 title 'a.pose'\nset ylabel '[m]'\nplot"));
  EXPECT_THAT(script, HasSubstr("set ylabel '[rad]'\nplot '" + csv.string() + "' skip 1 using 1:3 with lines title 'a.theta'\n"));
}

TEST(Plot, SameFileNameTwiceGetsANumber) {
  // Port a.m and the unit group a [m] would both be r_a_m.png.
  const fs::path csv = writeFile(scratchDir() / "r.csv", "time [s],a.x [m],a.y [m]\n0,1,2\n");
  const auto figures = planFigures(readResultColumns(csv), {{"a.x", "a.m"}}, csv, "out");
  ASSERT_EQ(figures.size(), 2u);
  EXPECT_EQ(figures[0].image, fs::path("out") / "r_a_m.png");
  EXPECT_EQ(figures[1].image, fs::path("out") / "r_a_m_2.png");
}

TEST(Plot, ColumnsWithoutAFiniteValueAreLeftOut) {
  // b.rate is NaN throughout (e.g. Z-Y-Z rates at gimbal lock); a.x is NaN only in its first row.
  const fs::path csv = writeFile(scratchDir() / "r.csv", "time [s],a.x [m],b.rate [rad/s],b.x [m]\n0,nan,nan,1\n1,2,nan,3\n");
  const auto columns = readResultColumns(csv);
  ASSERT_EQ(columns.size(), 3u);
  EXPECT_TRUE(columns[0].hasFiniteValue);
  EXPECT_FALSE(columns[1].hasFiniteValue);
  const auto figures = planFigures(columns, {{"b.rate", "b.twist"}}, csv, "out");
  ASSERT_EQ(figures.size(), 2u);  // a [m] and b [m]; b.twist would have no point
  ASSERT_EQ(figures[1].panels[0].columns.size(), 1u);
  EXPECT_EQ(figures[1].panels[0].columns[0].name, "b.x");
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
  const auto figures = planFigures(columns, {}, csv, "out");
  ASSERT_EQ(figures.size(), 1u);
  ASSERT_EQ(figures[0].panels[0].columns.size(), 1u);
  EXPECT_EQ(figures[0].panels[0].columns[0].name, "a.x");
  EXPECT_EQ(figures[0].panels[0].columns[0].index, 4u);  // gnuplot reads a quoted field as one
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

TEST(Plot, PageInlinesEachImageInBase64) {
  // RFC 4648's examples: "Man" -> TWFu, "Ma" -> TWE=, "M" -> TQ==.
  const fs::path dir = scratchDir();
  const std::string page = plotPage("r.csv & co", {{"a.pose", writeFile(dir / "a.png", "Man")},
                                                   {"b <m>", writeFile(dir / "b.png", "Ma")},
                                                   {"c", writeFile(dir / "c.png", "M")}});
  EXPECT_THAT(page, HasSubstr("<title>r.csv &amp; co</title>"));
  EXPECT_THAT(page, HasSubstr("<h2 id=\"figure0\">a.pose</h2>\n<img alt=\"a.pose\" src=\"data:image/png;base64,TWFu\">"));
  EXPECT_THAT(page, HasSubstr("<a href=\"#figure1\">b &lt;m&gt;</a>"));
  EXPECT_THAT(page, HasSubstr("base64,TWE=\""));
  EXPECT_THAT(page, HasSubstr("base64,TQ==\""));
  EXPECT_THROW(plotPage("x", {{"gone", dir / "missing.png"}}), HostError);
}

// A 2 x 3 grid of kp x kd (kp slowest) with metric = kp + 10 kd; case 4 failed.
SweepTable gridTable() {
  SweepTable t;
  t.parameters = {"ctrl.kp", "ctrl.kd"};
  t.metrics = {"err", "never"};
  t.metricDefinitions = {"rms e.norm (s.yaml:9)", "max e.x (s.yaml:10)"};
  t.status = {"ok", "ok", "ok", "ok", "failed", "ok"};
  t.parameterValues = {{1, 1, 1, 2, 2, 2}, {3, 4, 5, 3, 4, 5}};
  std::vector<double> err;
  for (int c = 0; c < 6; ++c) err.push_back(t.parameterValues[0][c] + 10 * t.parameterValues[1][c]);
  err[4] = NAN;
  t.metricValues = {err, std::vector<double>(6, NAN)};
  return t;
}

TEST(SweepPlot, AMetricAgainstOneParameterWithALinePerValueOfTheOther) {
  const SweepPlot plot = planSweepPlot(gridTable(), {}, "dir/study.h5", "out");
  EXPECT_EQ(plot.casesLeftOut, 1u);
  EXPECT_EQ(plot.emptyMetrics, std::vector<std::string>{"never"});
  ASSERT_EQ(plot.figures.size(), 1u);
  EXPECT_EQ(plot.figures[0].image, fs::path("out") / "study_err.png");
  const std::string& s = plot.figures[0].script;
  EXPECT_THAT(s, HasSubstr("set title 'err = rms e.norm'"));
  // Sorted by kd, then kp; the failed case (kp 2, kd 4) is not drawn.
  EXPECT_THAT(s, HasSubstr("$data << EOD\n1 31\n2 32\n\n\n1 41\n\n\n1 51\n2 52\nEOD\n"));
  EXPECT_THAT(s, HasSubstr("set xlabel 'ctrl.kp'\nset ylabel 'err'\n"));
  EXPECT_THAT(s, HasSubstr("$data index 2 using 1:2 with linespoints pt 7 title 'ctrl.kd = 5'"));
  EXPECT_THAT(s, HasSubstr("unset logscale x"));
}

TEST(SweepPlot, HeatMapOfAGridIsAnImage) {
  SweepTable t = gridTable();
  t.status[4] = "ok";
  t.metricValues[0][4] = 42;
  SweepPlotRequest request;
  request.metrics = {"err"};
  request.x = "ctrl.kd";
  request.heatmap = true;
  const SweepPlot plot = planSweepPlot(t, request, "study.h5", "out");
  ASSERT_EQ(plot.figures.size(), 1u);
  const std::string& s = plot.figures[0].script;
  // x = kd, y = kp: a scan line per kp.
  EXPECT_THAT(s, HasSubstr("$data << EOD\n3 1 31\n4 1 41\n5 1 51\n\n3 2 32\n4 2 42\n5 2 52\nEOD\n"));
  EXPECT_THAT(s, HasSubstr("set xlabel 'ctrl.kd'\nset ylabel 'ctrl.kp'\nset cblabel 'err'"));
  EXPECT_THAT(s, HasSubstr("using 1:2:3 with image"));
  EXPECT_EQ(plot.figures[0].image, fs::path("out") / "study_err.png");
}

TEST(SweepPlot, ScatteredCasesAreColouredPointsAndManyValuesOfByGiveAHeatMap) {
  // 12 random cases (x, y) over two decades and a bit of x: no grid, more than kMaxLines values of y.
  SweepTable t;
  t.parameters = {"p.x", "p.y"};
  t.metrics = {"m"};
  t.metricDefinitions = {""};
  t.parameterValues.assign(2, {});
  t.metricValues.assign(1, {});
  for (int c = 0; c < 12; ++c) {
    t.status.push_back("ok");
    t.parameterValues[0].push_back(0.5 * std::pow(1.6, c));  // 0.5 ... 88
    t.parameterValues[1].push_back(c * 0.1);
    t.metricValues[0].push_back(c);
  }
  t.status[11] = "failed";  // at (0.5 * 1.6^11, 1.1): a black cross
  t.metricValues[0][11] = NAN;
  const SweepPlot plot = planSweepPlot(t, {}, "r.h5", ".");
  ASSERT_EQ(plot.figures.size(), 1u);
  const std::string& s = plot.figures[0].script;
  EXPECT_THAT(s, HasSubstr("with points pt 7 ps 1.5 palette notitle, \\\n     $failed using 1:2 with points pt 2"));
  EXPECT_THAT(s, HasSubstr("$failed << EOD\n87.96"));  // 0.5 * 1.6^11 = 87.96...
  EXPECT_THAT(s, Not(HasSubstr("with image")));
  EXPECT_THAT(s, HasSubstr("set title 'm'\n"));
  EXPECT_THAT(s, HasSubstr("\nset logscale x\n"));  // x spans 176 : 1
}

TEST(SweepPlot, UnknownNamesAndImpossibleRequestsAreRefusedWithTheKnownOnes) {
  const SweepTable t = gridTable();
  auto message = [&](const SweepPlotRequest& r) {
    try {
      planSweepPlot(t, r, "r.h5", ".");
    } catch (const HostError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  SweepPlotRequest metric;
  metric.metrics = {"peak"};
  EXPECT_EQ(message(metric), "the sweep has no metric 'peak' (metrics: err, never)");
  SweepPlotRequest x;
  x.x = "ctrl.ki";
  EXPECT_EQ(message(x), "the sweep has no parameter 'ctrl.ki' (parameters: ctrl.kp, ctrl.kd)");
  SweepPlotRequest same;
  same.by = "ctrl.kp";
  EXPECT_THAT(message(same), HasSubstr("--by names the parameter on the x axis, 'ctrl.kp'"));
  SweepTable one = t;
  one.parameters.pop_back();
  one.parameterValues.pop_back();
  SweepPlotRequest heat;
  heat.heatmap = true;
  try {
    planSweepPlot(one, heat, "r.h5", ".");
    FAIL() << "accepted";
  } catch (const HostError& e) {
    EXPECT_THAT(e.what(), HasSubstr("a heat map needs two parameters; the sweep varies only 'ctrl.kp'"));
  }
}

}  // namespace
}  // namespace mechsim::host::test
