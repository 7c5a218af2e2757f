// The master: feedforward without delay, loops closed through state, the initialization exchange,
// failures mid-run, and bit-identical results on 1 and 2 threads.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "host_test_support.hpp"
#include "mechsim/host/csv_writer.hpp"
#include "mechsim/host/diagram.hpp"
#include "mechsim/host/error.hpp"
#include "mechsim/host/master.hpp"
#include "mechsim/host/scenario.hpp"

namespace mechsim::host::test {
namespace {

using ::testing::HasSubstr;

MemorySink run(const std::string& yaml, unsigned threads = 1) {
  Diagram d = Diagram::build(parseScenario(yaml, "master.yaml"), fixturePlugins());
  MemorySink sink;
  runDiagram(d, sink, onThreads(threads));
  return sink;
}

TEST(Master, FeedforwardChainSeesNoDelay) {
  const MemorySink sink = run(
      "experiment: {stop: 1, step: 0.1}\n"
      "components:\n"
      "  - {name: src, kind: fixture.source, parameters: {slope: 1.5}}\n"
      "  - {name: g1, kind: fixture.gain, parameters: {k: 3}}\n"
      "  - {name: g2, kind: fixture.gain, parameters: {k: -2}}\n"
      "connections: [src.out -> g1.in, g1.out -> g2.in]\n"
      "record: [src.y0, g2.out]\n");
  ASSERT_EQ(sink.rows.size(), 11u);
  EXPECT_EQ(sink.labels(), (std::vector<std::string>{"src.y0 [m]", "g2.y0 [m]", "g2.y1 [m]"}));
  for (std::size_t k = 0; k < sink.rows.size(); ++k) {
    const double t = sink.times[k];
    // In the same row: g2 = -2 * 3 * src. Exact: products by small integers of the same double.
    EXPECT_EQ(sink.rows[k][1], -2.0 * (3.0 * sink.rows[k][0]));
    // 1e-14: src's own clock is t_k-1 + h, which may differ from t_k = k h in the last bits.
    EXPECT_NEAR(sink.rows[k][0], 1.5 * t, 1e-14);
    EXPECT_NEAR(sink.rows[k][2], -6.0 * std::sin(t), 1e-14);
  }
}

TEST(Master, LoopClosedThroughStateFollowsExplicitEuler) {
  // x' = k x with x fed back through a gain: explicit Euler gives x_n = x0 (1 + h k)^n exactly up to
  // round-off of n products (relative 1e-13 covers 20 of them).
  const MemorySink sink = run(
      "experiment: {stop: 2, step: 0.1}\n"
      "components:\n"
      "  - {name: g, kind: fixture.gain, parameters: {k: -0.7}}\n"
      "  - {name: x, kind: fixture.integrator, parameters: {x0: 2}}\n"
      "connections: [x.x -> g.u0, g.y0 -> x.u]\n"
      "record: [x.x, g.y0]\n");
  ASSERT_EQ(sink.rows.size(), 21u);
  for (std::size_t n = 0; n < sink.rows.size(); ++n) {
    const double expected = 2.0 * std::pow(1.0 + 0.1 * -0.7, static_cast<double>(n));
    EXPECT_NEAR(sink.rows[n][0], expected, 1e-13 * expected) << "n = " << n;
    EXPECT_EQ(sink.rows[n][1], -0.7 * sink.rows[n][0]);  // the gain sees the same instant's state
  }
}

TEST(Master, InitializationExchangeGivesConsistentFirstRow) {
  // The first row (t = start) already holds g.y0 = k x0: the integrator left initialization before
  // its output was read, and the gain was set from it.
  const MemorySink sink = run(
      "experiment: {start: 1, stop: 2, step: 0.5}\n"
      "components:\n"
      "  - {name: x, kind: fixture.integrator, parameters: {x0: 3}}\n"
      "  - {name: g, kind: fixture.gain, parameters: {k: 4}}\n"
      "connections: [x.x -> g.u0]\n"
      "record: [g.y0]\n");
  EXPECT_EQ(sink.times, (std::vector<double>{1.0, 1.5, 2.0}));
  EXPECT_EQ(sink.rows[0][0], 12.0);
}

TEST(Master, EveryOutputIsRecordedWhenNothingIsSelected) {
  const MemorySink sink = run(
      "experiment: {stop: 1, step: 0.5}\n"
      "components:\n"
      "  - {name: src, kind: fixture.source}\n"
      "  - {name: x, kind: fixture.integrator}\n");
  EXPECT_EQ(sink.labels(), (std::vector<std::string>{"src.y0 [m]", "src.y1 [m]", "x.x [m]"}));
}

const std::string kFailing =
    "experiment: {stop: 2, step: 0.125}\n"
    "components:\n"
    "  - {name: src, kind: fixture.source}\n"
    "  - {name: f, kind: fixture.fail_at, parameters: {fail_time: 0.5}}\n"
    "record: [f.count, src.y0]\n";

TEST(Master, ComponentFailureStopsTheRunNamingComponentCallAndTime) {
  Diagram d = Diagram::build(parseScenario(kFailing, "fail.yaml"), fixturePlugins());
  MemorySink sink;
  try {
    runDiagram(d, sink, onThreads(2));
    FAIL() << "the run did not fail";
  } catch (const HostError& e) {
    EXPECT_THAT(e.what(), HasSubstr("component 'f' (kind fixture.fail_at): doStep at t = 0.5 s (h = 0.125 s) "
                                    "returned error: "));
    EXPECT_THAT(e.what(), HasSubstr("fixture fails as asked"));
  }
  // Rows at t = 0, 0.125, ..., 0.5: every communication point before the failing step.
  ASSERT_EQ(sink.rows.size(), 5u);
  for (std::size_t k = 0; k < sink.rows.size(); ++k) {
    EXPECT_EQ(sink.times[k], 0.125 * static_cast<double>(k));
    EXPECT_EQ(sink.rows[k][0], static_cast<double>(k));  // f.count: steps done
  }
}

TEST(Master, CsvKeepsEveryRowBeforeTheFailure) {
  const fs::path csv = scratchDir() / "fail.csv";
  Diagram d = Diagram::build(parseScenario(kFailing, "fail.yaml"), fixturePlugins());
  {
    CsvWriter writer(csv);
    EXPECT_THROW(runDiagram(d, writer, onThreads(1)), HostError);
    // Read while the writer is still open: rows must already be on disk (flushed per row).
    const auto lines = readLines(csv);
    ASSERT_EQ(lines.size(), 6u);
    EXPECT_EQ(lines[0], "time [s],f.count [1],src.y0 [m]");
    EXPECT_EQ(lines[1], "0,0,0");
    EXPECT_EQ(lines[5].substr(0, 6), "0.5,4,");
  }
}

// Three islands (a feedforward chain through two busy components, a loop, a lone busy component):
// every row bit for bit equal on 1, 2 and 3 threads, stepped in parallel in every step, and when
// the master chooses per step.
TEST(Master, ResultsAreBitIdenticalOnOneAndTwoThreads) {
  const std::string yaml =
      "experiment: {stop: 1, step: 0.01}\n"
      "components:\n"
      "  - {name: src, kind: fixture.source, parameters: {slope: 0.3}}\n"
      "  - {name: b1, kind: fixture.busy, parameters: {work: 200}}\n"
      "  - {name: b2, kind: fixture.busy, parameters: {work: 300}}\n"
      "  - {name: g, kind: fixture.gain, parameters: {k: 0.9}}\n"
      "  - {name: x, kind: fixture.integrator, parameters: {x0: 0.1}}\n"
      "  - {name: b3, kind: fixture.busy, parameters: {work: 100, u: 0.3}}\n"
      "connections: [src.y0 -> b1.u, b1.y -> b2.u, x.x -> g.u0, g.y0 -> x.u]\n";
  const MemorySink one = run(yaml, 1);
  const auto same = [&](const MemorySink& many, const std::string& how) {
    ASSERT_EQ(one.rows.size(), many.rows.size());
    EXPECT_EQ(one.times, many.times);
    for (std::size_t k = 0; k < one.rows.size(); ++k)
      ASSERT_EQ(std::memcmp(one.rows[k].data(), many.rows[k].data(), one.rows[k].size() * sizeof(double)), 0)
          << "row " << k << " differs on " << how;
  };
  for (unsigned threads : {2u, 3u}) same(run(yaml, threads), std::to_string(threads) + " threads");
  Diagram d = Diagram::build(parseScenario(yaml, "master.yaml"), fixturePlugins());
  MemorySink adaptive;
  runDiagram(d, adaptive, RunOptions{});
  same(adaptive, "2 threads, chosen per step");
}

// Every step ran on two threads when asked to, none on one; component times are measured on request.
TEST(Master, StatisticsCountParallelStepsAndComponentTimes) {
  const std::string yaml =
      "experiment: {stop: 20, step: 1}\n"
      "components:\n"
      "  - {name: light, kind: fixture.busy, parameters: {work: 10}}\n"
      "  - {name: heavy, kind: fixture.busy, parameters: {work: 100000}}\n";
  const auto statistics = [&](RunOptions options) {
    Diagram d = Diagram::build(parseScenario(yaml, "master.yaml"), fixturePlugins());
    MemorySink sink;
    return runDiagram(d, sink, options);
  };
  const RunStatistics two = statistics(onThreads(2));
  EXPECT_EQ(two.steps, 20u);
  EXPECT_EQ(two.parallelSteps, 20u);
  EXPECT_TRUE(two.componentSeconds.empty());
  RunOptions timed = onThreads(1);
  timed.timeComponents = true;
  const RunStatistics one = statistics(timed);
  EXPECT_EQ(one.parallelSteps, 0u);
  ASSERT_EQ(one.componentSeconds.size(), 2u);
  // 10^4 times the work: the heavy one takes longer by far more than any clock or scheduling noise.
  EXPECT_GT(one.componentSeconds[1], 10.0 * one.componentSeconds[0]);
}

// Two islands failing in the same step: the error names the first island's component on any
// number of threads.
TEST(Master, SimultaneousFailuresReportTheFirstIsland) {
  const std::string yaml =
      "experiment: {stop: 2, step: 0.125}\n"
      "components:\n"
      "  - {name: f1, kind: fixture.fail_at, parameters: {fail_time: 0.5}}\n"
      "  - {name: f2, kind: fixture.fail_at, parameters: {fail_time: 0.5}}\n";
  for (unsigned threads : {1u, 2u}) {
    Diagram d = Diagram::build(parseScenario(yaml, "fail2.yaml"), fixturePlugins());
    MemorySink sink;
    try {
      runDiagram(d, sink, onThreads(threads));
      FAIL() << "the run did not fail";
    } catch (const HostError& e) {
      EXPECT_THAT(e.what(), HasSubstr("component 'f1' (kind fixture.fail_at): doStep at t = 0.5 s")) << threads;
    }
    EXPECT_EQ(sink.rows.size(), 5u) << threads;
  }
}

// Islands run ahead of each other within a batch of steps, yet warnings are reported as on one
// thread: by time, then in island order, up to the failing step of a third island and not after.
TEST(Master, WarningsAndFailuresKeepTheirOrderWhenIslandsRunAhead) {
  const std::string yaml =
      "experiment: {stop: 2, step: 0.1}\n"
      "components:\n"
      "  - {name: s1, kind: fixture.source, parameters: {slope: 1}}\n"
      "  - {name: i, kind: fixture.integrator, parameters: {warn_above: 0.2}}\n"
      "  - {name: s2, kind: fixture.source, parameters: {slope: 1}}\n"
      "  - {name: j, kind: fixture.integrator, parameters: {warn_above: 0.05}}\n"
      "  - {name: f, kind: fixture.fail_at, parameters: {fail_time: 0.8}}\n"
      "connections: [s1.y0 -> i.u, s2.y0 -> j.u]\n";
  using Reported = std::vector<std::pair<std::string, double>>;
  const auto reported = [&](unsigned threads, std::size_t& rows) {
    Diagram d = Diagram::build(parseScenario(yaml, "ahead.yaml"), fixturePlugins());
    MemorySink sink;
    Reported warnings;
    RunOptions options = onThreads(threads);
    options.warning = [&](const RunWarning& w) { warnings.emplace_back(w.component, w.time); };
    EXPECT_THROW(runDiagram(d, sink, options), HostError);
    rows = sink.rows.size();
    return warnings;
  };
  std::size_t rows = 0;
  const Reported one = reported(1, rows);
  EXPECT_EQ(rows, 9u);  // t = 0, 0.1, ..., 0.8: the step from 0.8 failed
  ASSERT_FALSE(one.empty());
  for (std::size_t k = 1; k < one.size(); ++k) {
    EXPECT_LE(one[k - 1].second, one[k].second) << k;
    if (one[k - 1].second == one[k].second) {
      EXPECT_EQ(one[k - 1].first, "i") << k;  // i's island first
    }
  }
  EXPECT_LE(one.back().second, 0.8 + 1e-12);  // none from the steps after the failure
  for (unsigned threads : {2u, 3u}) {
    EXPECT_EQ(reported(threads, rows), one) << threads << " threads";
    EXPECT_EQ(rows, 9u) << threads << " threads";
  }
}

TEST(Master, ZeroThreadsIsRefused) {
  Diagram d = Diagram::build(parseScenario(kFailing, "fail.yaml"), fixturePlugins());
  MemorySink sink;
  EXPECT_THROW(runDiagram(d, sink, onThreads(0)), HostError);
}

}  // namespace
}  // namespace mechsim::host::test
