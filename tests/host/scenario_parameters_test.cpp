// Parameters reach the components: SI values, `_deg` keys, named parameter sets, input start values
// and --set overrides.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "host_test_support.hpp"
#include "mechsim/host/csv_writer.hpp"
#include "mechsim/host/diagram.hpp"
#include "mechsim/host/error.hpp"
#include "mechsim/host/master.hpp"
#include "mechsim/host/scenario.hpp"

namespace mechsim::host::test {
namespace {

using ::testing::HasSubstr;

MemorySink run(Scenario s) {
  Diagram d = Diagram::build(s, fixturePlugins());
  MemorySink sink;
  runDiagram(d, sink, onThreads(1));
  return sink;
}

const std::string kExperiment = "experiment: {start: 0, stop: 1, step: 0.25}\n";

TEST(ScenarioParameters, DegreesAreConvertedToRadians) {
  // phase_deg: 90 is phase = pi/2, so y1 = sin(t + pi/2) = cos(t).
  const MemorySink sink = run(parseScenario(kExperiment +
                                                "components:\n"
                                                "  - {name: a, kind: fixture.source, parameters: {phase_deg: 90}}\n",
                                            "deg.yaml"));
  const std::size_t y1 = sink.column("a.y1 [m]");
  ASSERT_EQ(sink.rows.size(), 5u);
  // 1e-15: sin(t + pi/2) against cos(t) differ by the rounding of pi/2 and of the sum only.
  for (std::size_t k = 0; k < sink.rows.size(); ++k) EXPECT_NEAR(sink.rows[k][y1], std::cos(sink.times[k]), 1e-15);
}

TEST(ScenarioParameters, NamedParameterSetIsAnEnumerationItem) {
  const std::string yaml = kExperiment +
                           "components:\n"
                           "  - {name: s, kind: fixture.sets, parameter_set: thesis}\n";
  // fixture.sets: gain = 1 for "default" (item 0), 2 for "thesis" (item 1); exact integers.
  EXPECT_EQ(run(parseScenario(yaml, "sets.yaml")).rows[0][0], 2.0);
  Scenario s = parseScenario(yaml, "sets.yaml");
  applyOverride(s, "s.parameter_set=default");
  EXPECT_EQ(run(s).rows[0][0], 1.0);
}

// Int64, Boolean, Enumeration and String parameters set from the file and --set; typed outputs connected
// to typed inputs; the CSV has Int64 and Boolean values as numbers and an Enumeration as its item name.
TEST(ScenarioParameters, TypedVariablesAreSetConnectedAndRecorded) {
  Scenario s = parseScenario(kExperiment +
                                 "components:\n"
                                 "  - {name: a, kind: fixture.typed, parameters: {count: -7, enabled: false, mode: fast, "
                                 "label: hello}}\n"
                                 "  - {name: b, kind: fixture.typed, parameters: {count: 9007199254740000}}\n"
                                 "connections: [a.total -> b.n, a.differs -> b.flag, a.mode_out -> b.mode_in]\n"
                                 "record: [a.total, a.differs, b.total, b.differs, b.mode_out, b.steps]\n",
                             "typed.yaml");
  applyOverride(s, "a.enabled=true");
  const fs::path csv = scratchDir() / "typed.csv";
  {
    Diagram d = Diagram::build(s, fixturePlugins());
    CsvWriter writer(csv);
    runDiagram(d, writer, onThreads(1));
  }
  // a: total = -7 + 0, differs = (true != false); b: total = 9007199254740000 - 7 (exact below 2^53),
  // differs = (true != true), mode_out = a's fast; steps counts b's steps.
  const std::string text = readFile(csv);
  EXPECT_THAT(text, HasSubstr("time [s],a.total [1],a.differs [1],b.total [1],b.differs [1],b.mode_out [1],b.steps [1]\n"
                              "0,-7,1,9007199254739993,0,fast,0\n"));
  EXPECT_THAT(text, HasSubstr("\n1,-7,1,9007199254739993,0,fast,4\n"));
}

// Strings connected and recorded as text, on one thread and on two (islands run ahead in batches):
// plain, and quoted as RFC 4180 asks where the text holds a comma, a quote or a line break.
TEST(ScenarioParameters, StringsAreConnectedAndRecordedAsText) {
  Scenario s = parseScenario(kExperiment +
                                 "components:\n"
                                 "  - {name: a, kind: fixture.typed, parameters: {label: plain}}\n"
                                 "  - {name: b, kind: fixture.typed, parameters: {label: 'say \"hi\", twice'}}\n"
                                 "  - {name: c, kind: fixture.typed}\n"
                                 "connections: [b.label_out -> c.label_in]\n"
                                 "record: [a.label_out, b.steps, c.label_out]\n",
                             "strings.yaml");
  for (unsigned threads : {1u, 2u}) {
    const fs::path csv = scratchDir() / ("strings" + std::to_string(threads) + ".csv");
    {
      Diagram d = Diagram::build(s, fixturePlugins());
      CsvWriter writer(csv);
      runDiagram(d, writer, onThreads(threads));
    }
    // c.label_out is b's label, through the connection (feedthrough: in the same row).
    const std::string text = readFile(csv);
    EXPECT_THAT(text, HasSubstr("time [s],a.label_out [1],b.steps [1],c.label_out [1]\n"
                                "0,plain,0,\"say \"\"hi\"\", twice\"\n"))
        << threads;
    EXPECT_THAT(text, HasSubstr("\n1,plain,4,\"say \"\"hi\"\", twice\"\n")) << threads;
  }
  // Recording every output includes the Strings.
  Scenario all = parseScenario(kExperiment + "components:\n  - {name: a, kind: fixture.typed}\n", "all.yaml");
  Diagram d = Diagram::build(all, fixturePlugins());
  std::vector<std::string> labels;
  for (const auto& r : d.recorded()) labels.push_back(r.label);
  EXPECT_THAT(labels, ::testing::Contains("a.label_out [1]"));
}

TEST(ScenarioParameters, OverrideReplacesTheFileValue) {
  Scenario s = parseScenario(kExperiment +
                                 "components:\n"
                                 "  - {name: a, kind: fixture.source, parameters: {slope: 2}}\n"
                                 "record: [a.y0]\n",
                             "set.yaml");
  applyOverride(s, "a.slope=-3.5");
  const MemorySink sink = run(s);
  // y0 = slope * t with t a multiple of 0.25: exact in binary floating point.
  EXPECT_EQ(sink.rows.back()[0], -3.5);
}

TEST(ScenarioParameters, StopOverrideShortensTheRunAndIsChecked) {
  Scenario s = parseScenario(kExperiment +
                                 "components:\n"
                                 "  - {name: a, kind: fixture.source, parameters: {slope: 2}}\n"
                                 "record: [a.y0]\n",
                             "stop.yaml");
  const std::size_t fullRows = run(s).rows.size();
  applyStop(s, "0.5");
  const MemorySink sink = run(s);
  EXPECT_EQ(sink.rows.size(), 3u);  // t = 0, 0.25, 0.5
  EXPECT_LT(sink.rows.size(), fullRows);
  EXPECT_EQ(sink.rows.back()[0], 1.0);  // y0 = 2 t at t = 0.5, exact
  const auto refused = [&](const std::string& stop, const std::string& reason) {
    try {
      applyStop(s, stop);
      ADD_FAILURE() << "--stop " << stop << " was accepted";
    } catch (const HostError& e) {
      EXPECT_NE(std::string(e.what()).find("--stop " + stop + ": " + reason), std::string::npos) << e.what();
    }
  };
  refused("abc", "not a finite number");
  refused("nan", "not a finite number");
  refused("0", "must be greater than experiment.start");
  refused("0.3", "stop - start is not a whole number of steps");
  EXPECT_EQ(s.experiment.stop, 0.5);  // a refused value changes nothing
}

TEST(ScenarioParameters, UnconnectedInputTakesItsStartValue) {
  // x(t) = x0 + u t with explicit Euler is exact for constant u (binary fractions: exact sums).
  const MemorySink sink = run(parseScenario(kExperiment +
                                                "components:\n"
                                                "  - {name: i, kind: fixture.integrator, parameters: {x0: 1, u: 0.5}}\n",
                                            "input.yaml"));
  EXPECT_EQ(sink.rows.front()[0], 1.0);
  EXPECT_EQ(sink.rows.back()[0], 1.5);
}

TEST(ScenarioParameters, ConnectedInputCannotBeGivenAValue) {
  const Scenario s = parseScenario(kExperiment +
                                       "components:\n"
                                       "  - {name: a, kind: fixture.source}\n"
                                       "  - {name: i, kind: fixture.integrator, parameters: {u: 0.5}}\n"
                                       "connections: [a.y0 -> i.u]\n",
                                   "both.yaml");
  try {
    Diagram::build(s, fixturePlugins());
    FAIL() << "accepted";
  } catch (const HostError& e) {
    EXPECT_THAT(e.what(), HasSubstr("both.yaml:4: component 'i' (kind fixture.integrator): input 'u' is connected at "
                                    "both.yaml:5"));
  }
}

}  // namespace
}  // namespace mechsim::host::test
