// FMU import with the hand-written FMUs (lag_gain/, FMI 3.0 and 2.0): the variable table from
// modelDescription.xml, a scenario in which a mechsim trajectory block drives the lag and the gain
// (closed-form checks), the logger, algebraic loops, ignored variable types, failures and the
// temporary folder, and `mechsim describe` of an FMU.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <mutex>

#include "fmi_import_support.hpp"
#include "mechsim/fmi/import/imported_fmu.hpp"
#include "mechsim/host/error.hpp"
#include "mechsim/host/variable_lookup.hpp"

namespace mechsim::fmi::test {
namespace {

using host::Diagram;
using host::HostError;

class LagGain : public ::testing::TestWithParam<int> {
 protected:
  int version() const { return GetParam(); }
  std::string fmu() const { return lagGainFmu(version()).string(); }
  const char* intType() const { return version() == 3 ? "Int32" : "Integer"; }
};

std::vector<std::string> namesOf(const ComponentInfo& info, const std::vector<ValueRef>& refs) {
  std::vector<std::string> names;
  for (ValueRef r : refs) names.push_back(host::findVariable(info, r)->name);
  return names;
}

TEST_P(LagGain, VariablesDependenciesAndIgnoredTypesComeFromTheModelDescription) {
  const FmuInspection i = inspectFmu(fmu());
  const FmuDescription& d = i.description;
  EXPECT_EQ(d.fmiVersion, version());
  EXPECT_EQ(d.modelName, "lag_gain");
  EXPECT_EQ(d.modelIdentifier, "lag_gain");
  EXPECT_TRUE(i.hasBinary);
  EXPECT_EQ(i.binary, std::string("binaries/") + (version() == 3 ? "x86_64-linux" : "linux64") + "/lag_gain.so");
  EXPECT_TRUE(d.canHandleVariableStepSize);
  EXPECT_TRUE(d.info.canGetAndSetState);
  // time (independent) is left out; steps is an FMI 3.0 Int32, which the host ignores (with its type),
  // and an FMI 2.0 Integer, which it imports as an Int64.
  std::vector<std::string> names;
  for (const auto& v : d.info.variables) names.push_back(v.name);
  std::vector<std::string> expected = {"T", "k", "u", "v", "y", "y0", "g"};
  if (version() == 2) {
    expected.push_back("steps");
    EXPECT_EQ(host::findVariable(d.info, "steps")->type, VariableType::int64);
    EXPECT_TRUE(d.ignored.empty());
  } else {
    ASSERT_EQ(d.ignored.size(), 1u);
    EXPECT_EQ(d.ignored[0].name, "steps");
    EXPECT_EQ(d.ignored[0].type, intType());
  }
  EXPECT_EQ(names, expected);
  const auto* T = host::findVariable(d.info, "T");
  EXPECT_EQ(T->causality, Causality::parameter);
  EXPECT_EQ(T->variability, Variability::fixed);
  EXPECT_EQ(T->unit, "s");
  EXPECT_EQ(T->start, Value(0.1));
  EXPECT_EQ(host::findVariable(d.info, "k")->unit, "1");
  EXPECT_EQ(host::findVariable(d.info, "y")->initial, Initial::calculated);
  // y: dependencies="" (state only); g: no attribute, so every input (the standard's default).
  EXPECT_TRUE(host::findVariable(d.info, "y")->dependsOn.empty());
  EXPECT_EQ(namesOf(d.info, host::findVariable(d.info, "g")->dependsOn), (std::vector<std::string>{"u", "v"}));
}

// trajectory.quintic (blocks plugin) drives u with position.x and v with position.y.
std::string scenario(const std::string& fmu, const std::string& lagParameters, double stop = 1.0) {
  return "experiment: {start: 0, stop: " + std::to_string(stop) + ", step: 0.001}\n"
         "components:\n"
         "  - name: traj\n"
         "    kind: trajectory.quintic\n"
         "    parameters: {end.x: 0.5, end.y: -0.25, duration: 1}\n"
         "  - name: lag\n"
         "    kind: fmu\n"
         "    file: " + fmu + "\n"
         "    parameters: {" + lagParameters + "}\n"
         "connections:\n"
         "  - traj.position.x -> lag.u\n"
         "  - traj.position.y -> lag.v\n"
         "record: [traj.position.x, traj.position.y, lag.y, lag.g]\n";
}

// Rows of a scenario run in this process; `log` receives the FMU's logger messages.
MemorySink run(const fs::path& file, const FmuLog& log = {}) {
  const host::Scenario s = host::loadScenario(file);
  Diagram d = Diagram::build(s, plugins(), log);
  MemorySink sink;
  host::runDiagram(d, sink);
  return sink;
}

// u(t) = X s(t / D), s = 10 r^3 - 15 r^4 + 6 r^5 (rest to rest), and its n-th derivative.
double quintic(double X, double D, double t, int n) {
  const double c[6] = {0, 0, 0, 10 * X / std::pow(D, 3), -15 * X / std::pow(D, 4), 6 * X / std::pow(D, 5)};
  double sum = 0.0;
  for (int p = n; p <= 5; ++p) {
    double factor = c[p];
    for (int k = 0; k < n; ++k) factor *= p - k;
    sum += factor * std::pow(t, p - n);
  }
  return sum;
}

TEST_P(LagGain, LagAndGainDrivenByATrajectoryBlockMatchTheClosedFormSolutions) {
  const fs::path dir = scratchDir();
  const double T = 0.05, k = 3.0, X = 0.5, D = 1.0, h = 0.001;
  const MemorySink r = run(writeText(dir / "lag.yaml", scenario(fmu(), "T: 0.05, k: 3")));
  const auto t = r.times();
  const auto u = r.column("traj.position.x [m]"), v = r.column("traj.position.y [m]");
  const auto y = r.column("lag.y [1]"), g = r.column("lag.g [1]");
  ASSERT_EQ(t.size(), 1001u);

  // The gain is direct feedthrough: the master reads g after setting v at the same instant, so
  // g = k v to the last bit (the same product) in every row, including t = 0.
  for (std::size_t n = 0; n < t.size(); ++n) ASSERT_EQ(g[n], k * v[n]) << "t = " << t[n];

  double worstSampled = 0.0, worstContinuous = 0.0;
  for (std::size_t n = 0; n < t.size(); ++n) {
    // The lag under the sample-and-hold input the master gives it (u_j held on [t_j, t_j+1]), in
    // closed form: y(t_n) = sum_j u_j (exp(-(t_n - t_j+1)/T) - exp(-(t_n - t_j)/T)) (y0 = 0).
    // Tolerance 1e-12: the FMU's recursion over 1000 steps and this sum each round off by a few ulp
    // of values below 1 per step (1000 * 4 * 1.1e-16 = 4.4e-13).
    double sampled = 0.0;
    for (std::size_t j = 0; j < n; ++j)
      sampled += u[j] * (std::exp(-(t[n] - t[j + 1]) / T) - std::exp(-(t[n] - t[j]) / T));
    worstSampled = std::max(worstSampled, std::abs(y[n] - sampled));
    // The lag under the continuous input: y = sum_n (-T)^n u^(n)(t) - (same at 0) exp(-t/T). The
    // lag has unit DC gain and a positive impulse response, so |y_held - y| <= max|u - u_held| <=
    // h max|u'| = h * 1.875 X / D (at r = 1/2).
    double particular = 0.0, atZero = 0.0;
    for (int d = 0; d <= 5; ++d) {
      particular += std::pow(-T, d) * quintic(X, D, t[n], d);
      atZero += std::pow(-T, d) * quintic(X, D, 0.0, d);
    }
    worstContinuous = std::max(worstContinuous, std::abs(y[n] - (particular - atZero * std::exp(-t[n] / T))));
    // The block itself; 1e-14: another evaluation order of the same polynomial (terms up to 7.5 X).
    ASSERT_NEAR(u[n], quintic(X, D, t[n], 0), 1e-14) << "t = " << t[n];
  }
  EXPECT_LT(worstSampled, 1e-12);
  EXPECT_LT(worstContinuous, h * 1.875 * X / D);
  char worst[64];
  std::snprintf(worst, sizeof worst, "held input %.3g, continuous input %.3g", worstSampled, worstContinuous);
  RecordProperty("worst_errors", worst);
  // The hold delays the input by h/2 on average, so y_held(t) ~ y(t - h/2) = y(t) - (h/2) y'(t): at
  // t = 0.5 s, within 10 % (the next terms are O(h/T) = 2 % and O(h^2)).
  const std::size_t mid = 500;
  double particular = 0.0, rate = 0.0, atZero = 0.0;
  for (int d = 0; d <= 5; ++d) {
    particular += std::pow(-T, d) * quintic(X, D, t[mid], d);
    rate += std::pow(-T, d) * quintic(X, D, t[mid], d + 1);
    atZero += std::pow(-T, d) * quintic(X, D, 0.0, d);
  }
  rate += atZero / T * std::exp(-t[mid] / T);
  const double continuous = particular - atZero * std::exp(-t[mid] / T);
  EXPECT_NEAR((y[mid] - continuous) / (-0.5 * h * rate), 1.0, 0.1);
}

TEST_P(LagGain, LoggerMessagesReachTheRunLogWithTheInstanceName) {
  const fs::path dir = scratchDir();
  std::mutex mutex;
  std::vector<std::string> lines;
  run(writeText(dir / "lag.yaml", scenario(fmu(), "T: 0.05", 0.01)), [&](const FmuLogMessage& m) {
    const std::lock_guard<std::mutex> lock(mutex);
    lines.push_back(m.instance + "|" + toString(m.status) + "|" + m.category + "|" + m.message);
  });
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "lag|ok|logEvents|lag_gain (FMI " + std::string(version() == 3 ? "3.0" : "2.0") + ") instantiated");
  // The host's own count of what it ignores (the FMI 3.0 Int32), in the same log.
  if (version() == 3) {
    EXPECT_EQ(lines[1], "lag|warning|mechsim|1 variable(s) of a type or kind the host cannot exchange are ignored: steps (" +
                            std::string(intType()) + ")");
  }
}

TEST_P(LagGain, TwoIslandsOfFmusGiveTheSameRowsOnTwoThreadsAsOnOne) {
  const fs::path dir = scratchDir();
  // Two unconnected copies of the trajectory-and-lag diagram: two islands for the step pool.
  std::string text = scenario(fmu(), "T: 0.05, k: 3", 0.2);
  const std::string second = "  - name: traj2\n    kind: trajectory.quintic\n    parameters: {end.x: -1, duration: 1}\n"
                             "  - name: lag2\n    kind: fmu\n    file: " + fmu() + "\n";
  text = replaced(text, "connections:\n", second + "connections:\n  - traj2.position.x -> lag2.u\n");
  text = replaced(text, "record: [", "record: [lag2.y, ");
  const host::Scenario s = host::loadScenario(writeText(dir / "islands.yaml", text));
  std::vector<MemorySink> sinks(2);
  for (unsigned threads : {1u, 2u}) {
    Diagram d = Diagram::build(s, plugins());
    ASSERT_EQ(d.islands().size(), 2u);
    host::RunOptions options;
    options.threads = threads;
    options.adaptive = false;  // every step on min(threads, islands) threads
    const host::RunStatistics stats = host::runDiagram(d, sinks[threads - 1], options);
    EXPECT_EQ(stats.parallelSteps, threads == 2 ? stats.steps : 0u);
  }
  for (const char* column : {"lag.y [1]", "lag.g [1]", "lag2.y [1]"}) EXPECT_EQ(sinks[0].column(column), sinks[1].column(column)) << column;
  EXPECT_LT(sinks[0].column("lag2.y [1]").back(), -0.01);  // it followed its own trajectory (u(0.2 s) = -0.058)
}

TEST_P(LagGain, OutputsWithoutDependencyInformationCloseAlgebraicLoops) {
  const fs::path dir = scratchDir();
  // g1 -> v2 and g2 -> v1: g depends on v by the default, so this is a loop; y -> u is not.
  const std::string text = "experiment: {stop: 0.01, step: 0.001}\n"
                           "components:\n"
                           "  - {name: a, kind: fmu, file: " + fmu() + "}\n"
                           "  - {name: b, kind: fmu, file: " + fmu() + "}\n"
                           "connections:\n"
                           "  - a.g -> b.v\n"
                           "  - b.g -> a.v\n";
  try {
    Diagram::build(host::loadScenario(writeText(dir / "loop.yaml", text)), plugins());
    FAIL() << "the loop was not refused";
  } catch (const HostError& e) {
    EXPECT_NE(std::string(e.what()).find("algebraic loop"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("direct-feedthrough cycle b.v -> b.g -> a.v -> a.g -> b.v"), std::string::npos) << e.what();
  }
  // Through the lags' states the same wiring is no loop.
  const std::string states = replaced(replaced(text, "a.g -> b.v", "a.y -> b.u"), "b.g -> a.v", "b.y -> a.u");
  EXPECT_NO_THROW(run(writeText(dir / "states.yaml", states)));
}

// FMI 3.0: steps is an Int32, which the host cannot exchange; FMI 2.0: an Integer, recorded as a number
// (the step count the FMU keeps).
TEST_P(LagGain, AVariableOfAnotherTypeIsAClearErrorWhenUsed) {
  const fs::path dir = scratchDir();
  std::string text = scenario(fmu(), "T: 0.05", 0.01);
  text = replaced(text, "record: [traj.position.x,", "record: [lag.steps, traj.position.x,");
  if (version() == 2) {
    const MemorySink r = run(writeText(dir / "steps.yaml", text));
    const auto steps = r.column("lag.steps [1]");
    ASSERT_EQ(steps.size(), 11u);
    for (std::size_t n = 0; n < steps.size(); ++n) EXPECT_EQ(steps[n], static_cast<double>(n));
    return;
  }
  try {
    Diagram::build(host::loadScenario(writeText(dir / "steps.yaml", text)), plugins());
    FAIL() << "recording an Int32 was accepted";
  } catch (const HostError& e) {
    EXPECT_NE(std::string(e.what()).find("variable 'steps' of component 'lag' (kind fmu '" + fmu() + "') is of type " +
                                         intType() + ": the host exchanges only Float64, Int64, Boolean, String and "
                                         "Enumeration variables"),
              std::string::npos)
        << e.what();
  }
}

TEST_P(LagGain, TheFileIsRelativeToTheScenarioFile) {
  const fs::path dir = scratchDir();
  fs::create_directories(dir / "fmus");
  fs::copy_file(fmu(), dir / "fmus" / "lag.fmu");
  const MemorySink r = run(writeText(dir / "lag.yaml", scenario("fmus/lag.fmu", "T: 0.05", 0.01)));
  EXPECT_EQ(r.times().size(), 11u);
}

TEST_P(LagGain, TheTemporaryFolderGoesWithTheComponentAlsoAfterFailures) {
  const fs::path dir = scratchDir();
  const TemporaryDirectory tmp(dir / "tmp");
  {
    const host::Scenario s = host::loadScenario(writeText(dir / "ok.yaml", scenario(fmu(), "T: 0.05", 0.01)));
    Diagram d = Diagram::build(s, plugins());
    const auto inUse = leftovers(dir / "tmp");
    ASSERT_EQ(inUse.size(), 1u);
    EXPECT_EQ(inUse[0].rfind("mechsim-fmu-", 0), 0u);
    EXPECT_TRUE(fs::exists(dir / "tmp" / inUse[0] / "modelDescription.xml"));
    MemorySink sink;
    host::runDiagram(d, sink);
  }
  EXPECT_TRUE(leftovers(dir / "tmp").empty());
  // T = 0: the FMU refuses to leave initialization, the run fails.
  {
    const host::Scenario s = host::loadScenario(writeText(dir / "bad.yaml", scenario(fmu(), "T: 0", 0.01)));
    Diagram d = Diagram::build(s, plugins());
    MemorySink sink;
    try {
      host::runDiagram(d, sink);
      FAIL() << "T = 0 was accepted";
    } catch (const HostError& e) {
      const std::string function = version() == 3 ? "fmi3ExitInitializationMode" : "fmi2ExitInitializationMode";
      EXPECT_NE(std::string(e.what()).find("component 'lag' (kind fmu '" + fmu() + "'): exitInitialization at t = 0 s returned error: " +
                                           function + " returned error: T = 0 s: the time constant must be > 0"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_TRUE(leftovers(dir / "tmp").empty());
  // A failure while opening (the binary lacks a function) removes the folder at once.
  auto entries = entriesOf(fmu());
  const std::string binary = std::string("binaries/") + (version() == 3 ? "x86_64-linux" : "linux64") + "/lag_gain.so";
  entries[binary] = entriesOf(lagGainFmu(version() == 3 ? 2 : 3))[std::string("binaries/") +
                                                                   (version() == 3 ? "linux64" : "x86_64-linux") + "/lag_gain.so"];
  EXPECT_THROW(importFmu(writeZip(dir / "wrong.fmu", entries), "x"), FmuError);
  EXPECT_TRUE(leftovers(dir / "tmp").empty());
}

TEST_P(LagGain, CallsOutOfOrderAreRefusedBeforeTheyReachTheFmu) {
  ImportedFmu f = importFmu(fmu(), "lag");
  Component& c = *f.component;
  const ValueRef y = 5;
  double value = 0.0;
  EXPECT_EQ(c.doStep(0.0, 0.001), Status::error);
  EXPECT_NE(c.lastMessage().find("doStep is not allowed in phase instantiated"), std::string::npos) << c.lastMessage();
  EXPECT_EQ(c.getReal(&y, 1, &value), Status::error);
  const ValueRef u = 3;
  const double nan = std::nan("");
  EXPECT_EQ(c.setReal(&u, 1, &nan), Status::error);
  EXPECT_EQ(c.lastMessage(), "setReal: 'u' = NaN refused: not finite");
  ASSERT_EQ(c.enterInitialization(1e-8, 0.0, 1.0), Status::ok);
  EXPECT_EQ(c.lastMessage(), "");
  ComponentState state;
  EXPECT_EQ(c.saveState(state), Status::error);  // only in step mode
  EXPECT_NE(c.lastMessage().find("saveState is not allowed in phase initialization mode"), std::string::npos)
      << c.lastMessage();
  ASSERT_EQ(c.exitInitialization(), Status::ok);
  ASSERT_EQ(c.doStep(0.0, 0.001), Status::ok);
  ASSERT_EQ(c.terminate(), Status::ok);
  EXPECT_EQ(c.doStep(0.001, 0.001), Status::error);
  EXPECT_EQ(c.getReal(&y, 1, &value), Status::ok);  // reading stays allowed after terminate
}

INSTANTIATE_TEST_SUITE_P(Fmi, LagGain, ::testing::Values(3, 2),
                         [](const ::testing::TestParamInfo<int>& p) { return "fmi" + std::to_string(p.param); });

TEST(FmiDescribeFmu, PrintsVariablesCapabilitiesAndIgnoredVariables) {
  const CommandResult r = runMechsim(std::string("describe ") + MECHSIM_LAG_GAIN_FMU3);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* expected :
       {": FMI 3.0 Co-Simulation FMU, model lag_gain: first-order lag", "instantiation token {a5e0c1d2-lag-gain-fmi3}",
        "binary binaries/x86_64-linux/lag_gain.so: present (binaries/ holds: x86_64-linux)",
        "variable step size: yes, get/set FMU state: yes", "ref  name  type     causality  variability",
        "g     Float64  output",
        "u, v", "steps  Int32  the host exchanges only Float64, Int64, Boolean, String and Enumeration variables"})
    EXPECT_NE(r.output.find(expected), std::string::npos) << expected << "\n" << r.output;
  const CommandResult bad = runMechsim("describe /nonexistent.fmu");
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.output.find("FMU '/nonexistent.fmu': no such file"), std::string::npos) << bad.output;
}

TEST(FmiRunFmu, TheFmuLoggerWritesToTheRunLogWithTheInstanceName) {
  const fs::path dir = scratchDir();
  const fs::path file = writeText(dir / "lag.yaml", scenario(MECHSIM_LAG_GAIN_FMU3, "T: 0.05", 0.01));
  const CommandResult r = runMechsim("run '" + file.string() + "' -o '" + (dir / "lag.csv").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("mechsim run: FMU instance 'lag' [ok, logEvents]: lag_gain (FMI 3.0) instantiated\n"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("mechsim run: FMU instance 'lag' [warning, mechsim]: 1 variable(s) of a type or kind the host "
                          "cannot exchange are ignored: steps (Int32)\n"),
            std::string::npos) << r.output;
  // A failure in the FMU: its message reaches both the log and the error.
  const CommandResult bad = runMechsim("run '" + file.string() + "' --set lag.T=0 -o '" + (dir / "bad.csv").string() + "'");
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.output.find("mechsim run: FMU instance 'lag' [error, logStatusError]: T = 0 s: the time constant must be > 0"),
            std::string::npos) << bad.output;
}

TEST(FmiKindFmu, KindFmuNeedsAFileAndTakesNoNamedParameterSet) {
  auto error = [](const std::string& text) {
    try {
      host::parseScenario(text, "s.yaml");
    } catch (const HostError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string head = "experiment: {stop: 1, step: 0.1}\ncomponents:\n";
  EXPECT_EQ(error(head + "  - {name: m, kind: fmu}\n"), "s.yaml:3: component 'm' (kind fmu): missing key 'file'");
  EXPECT_EQ(error(head + "  - {name: m, kind: blocks.gain, file: m.fmu}\n"),
            "s.yaml:3: component 'm': 'file' names an FMU and is only for kind fmu (this is kind blocks.gain)");

}

}  // namespace
}  // namespace mechsim::fmi::test
