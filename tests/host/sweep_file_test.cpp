// The sweep file reader: every error class names file:line and the key; a valid file's fields.
// Line numbers are those of the YAML text in each test (counted from 1).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "host_test_support.hpp"
#include "mechsim/host/error.hpp"
#include "mechsim/host/sweep.hpp"

namespace mechsim::host::test {
namespace {

using ::testing::HasSubstr;

const std::string kHead = "scenario: base.yaml\n";
const std::string kMetric = "metrics: [{name: peak, max_abs: g.y0}]\n";

std::string errorOf(const std::string& yaml) {
  try {
    parseSweep(yaml, "dir/s.yaml");
  } catch (const HostError& e) {
    return e.what();
  }
  ADD_FAILURE() << "sweep file was accepted:\n" << yaml;
  return "";
}

TEST(SweepFile, ReadsEveryField) {
  const Sweep s = parseSweep(
      "scenario: ../base.yaml\n"
      "stop: 0.5\n"
      "vary:\n"
      "  - {set: src.slope, values: [1, 2.5]}\n"
      "  - {set: src.phase_deg, linspace: [0, 90, 4]}\n"
      "  - {set: g.k, uniform: [-1, 1]}\n"
      "samples: 3\n"
      "seed: 7\n"
      "metrics:\n"
      "  - {name: peak, max_abs: g.y0}\n"
      "  - {name: area, integral: src.out}\n"
      "keep: all\n"
      "output: r.h5\n",
      "dir/s.yaml");
  EXPECT_EQ(s.scenario, std::filesystem::path("dir/../base.yaml"));  // relative to the sweep file
  EXPECT_EQ(*s.stop, "0.5");
  ASSERT_EQ(s.axes.size(), 3u);
  EXPECT_EQ(s.axes[1].kind, AxisKind::linspace);
  EXPECT_EQ(s.axes[1].where, "dir/s.yaml:5");
  EXPECT_TRUE(s.axes[2].random());
  EXPECT_EQ(s.samples, 3u);
  EXPECT_EQ(s.seed, 7u);
  ASSERT_EQ(s.metrics.size(), 2u);
  EXPECT_EQ(s.metrics[1].kind, MetricKind::integral);
  EXPECT_EQ(s.metrics[1].target, "src.out");
  EXPECT_EQ(s.keep, Keep::all);
  EXPECT_EQ(s.output, std::filesystem::path("r.h5"));
  EXPECT_EQ(sweepParameters(s), (std::vector<std::string>{"src.slope", "src.phase_deg", "g.k"}));
  // Without `output`: the sweep file's name with .h5, in the working directory.
  EXPECT_EQ(parseSweep(kHead + "vary: [{set: a.b, values: [1]}]\n" + kMetric, "dir/s.yaml").output,
            std::filesystem::path("s.h5"));
}

TEST(SweepFile, EveryErrorNamesFileLineAndKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"- 1\n", "dir/s.yaml:1: a sweep file must be a mapping"},
      {kHead + "vary: [{set: a.b, values: [1]}]\n" + kMetric + "bogus: 1\n",
       "dir/s.yaml:4: sweep: unknown key 'bogus'"},
      {"vary: [{set: a.b, values: [1]}]\n" + kMetric, "dir/s.yaml:1: sweep: missing key 'scenario'"},
      {kHead + kMetric, "sweep: missing key 'vary'"},
      {kHead + "vary: []\n" + kMetric, "dir/s.yaml:2: vary: no axis"},
      {kHead + "vary: {a: 1}\n" + kMetric, "dir/s.yaml:2: vary must be a list"},
      {kHead + "vary:\n  - {values: [1]}\n" + kMetric, "dir/s.yaml:3: vary[0]: missing key 'set'"},
      {kHead + "vary:\n  - {set: ab, values: [1]}\n" + kMetric, "dir/s.yaml:3: vary[0].set: 'ab' is not of the form component.parameter"},
      {kHead + "vary:\n  - {set: a.b}\n" + kMetric, "dir/s.yaml:3: vary[0]: no values (give one of: cases, disc, linspace"},
      {kHead + "vary:\n  - {set: a.b, values: [1], linspace: [0, 1, 2]}\n" + kMetric,
       "dir/s.yaml:3: vary[0]: both 'values' and 'linspace'"},
      {kHead + "vary:\n  - {set: a.b, grid: [1]}\n" + kMetric, "dir/s.yaml:3: vary[0]: unknown key 'grid'"},
      {kHead + "vary:\n  - {set: a.b, values: []}\n" + kMetric, "dir/s.yaml:3: vary[0].values is empty"},
      {kHead + "vary:\n  - {set: a.b, values: [1, x]}\n" + kMetric,
       "dir/s.yaml:3: vary[0].values[1] must be a finite number, got 'x'"},
      {kHead + "vary:\n  - {set: a.b, linspace: [0, 1]}\n" + kMetric,
       "dir/s.yaml:3: vary[0].linspace must be [first, last, count]"},
      {kHead + "vary:\n  - {set: a.b, linspace: [0, 1, 2.5]}\n" + kMetric,
       "dir/s.yaml:3: vary[0].linspace count must be a whole number from 2 to 1000000, got '2.5'"},
      {kHead + "vary:\n  - {set: a.b, logspace: [0, 1, 3]}\n" + kMetric,
       "dir/s.yaml:3: vary[0].logspace: first and last must be > 0"},
      {kHead + "vary:\n  - {set: a.b, uniform: [1, 1]}\nsamples: 2\n" + kMetric,
       "dir/s.yaml:3: vary[0].uniform: high must be greater than low"},
      {kHead + "vary:\n  - {set: a.b, normal: [0, -1]}\nsamples: 2\n" + kMetric, "dir/s.yaml:3: vary[0].normal: sd must be > 0"},
      {kHead + "vary:\n  - {set: a.b, uniform: [0, 1]}\n" + kMetric, "dir/s.yaml:3: vary: a random axis (uniform, normal or disc) needs 'samples'"},
      {kHead + "vary:\n  - {set: a.b, disc: [0, 0, 1]}\nsamples: 2\n" + kMetric,
       "dir/s.yaml:3: vary[0].set: a disc sets two parameters, e.g. [traj.end.x, traj.end.y]"},
      {kHead + "vary:\n  - {set: [a.b, a.b], disc: [0, 0, 1]}\nsamples: 2\n" + kMetric,
       "dir/s.yaml:3: vary[0].set: the disc's two parameters are both 'a.b'"},
      {kHead + "vary:\n  - {set: [a.b, c], disc: [0, 0, 1]}\nsamples: 2\n" + kMetric,
       "dir/s.yaml:3: vary[0].set: 'c' is not of the form component.parameter"},
      {kHead + "vary:\n  - {set: [a.b, a.c], disc: [0, 1]}\nsamples: 2\n" + kMetric,
       "dir/s.yaml:3: vary[0].disc must be [centre 1, centre 2, radius]"},
      {kHead + "vary:\n  - {set: [a.b, a.c], disc: [0, 1, 0]}\nsamples: 2\n" + kMetric,
       "dir/s.yaml:3: vary[0].disc: radius must be > 0"},
      {kHead + "vary:\n  - {set: a.b, values: [1]}\nsamples: 4\n" + kMetric, "dir/s.yaml:4: samples: no axis is random"},
      {kHead + "vary:\n  - {set: a.b, uniform: [0, 1]}\nsamples: 0\n" + kMetric, "dir/s.yaml:4: samples must be a whole number"},
      {kHead + "vary:\n  - {set: a.b, uniform: [0, 1]}\nsamples: 2\nseed: -1\n" + kMetric, "dir/s.yaml:5: seed must be a whole number"},
      {kHead + "vary:\n  - {set: a.b, values: [1]}\n  - {set: a.b, values: [2]}\n" + kMetric,
       "dir/s.yaml:4: vary[1]: parameter 'a.b' is varied twice (also at dir/s.yaml:3)"},
      {kHead + "vary:\n  - {set: a.b, cases: c.csv}\n" + kMetric,
       "dir/s.yaml:3: vary[0]: a cases file names its parameters in its header, not with 'set'"},
      {kHead + "vary:\n  - {cases: missing.csv}\n" + kMetric, "dir/s.yaml:3: cases file 'dir/missing.csv' cannot be opened"},
      {kHead + "vary: [{set: a.b, values: [1]}]\nmetrics:\n  - {name: p, max_abs: g.y0, min: g.y0}\n",
       "dir/s.yaml:4: metrics[0]: both 'max_abs' and 'min'"},
      {kHead + "vary: [{set: a.b, values: [1]}]\nmetrics:\n  - {name: p}\n", "dir/s.yaml:4: metrics[0]: no reduction"},
      {kHead + "vary: [{set: a.b, values: [1]}]\nmetrics:\n  - {name: p, median: g.y0}\n",
       "dir/s.yaml:4: metrics[0]: unknown key 'median'"},
      {kHead + "vary: [{set: a.b, values: [1]}]\nmetrics:\n  - {max: g.y0}\n", "dir/s.yaml:4: metrics[0]: missing key 'name'"},
      {kHead + "vary: [{set: a.b, values: [1]}]\nmetrics:\n  - {name: 2p, max: g.y0}\n",
       "dir/s.yaml:4: metrics[0]: metric name '2p' must be letters"},
      {kHead + "vary: [{set: a.b, values: [1]}]\nmetrics:\n  - {name: status, max: g.y0}\n",
       "dir/s.yaml:4: metrics[0]: metric name 'status' is a column of the results table"},
      {kHead + "vary: [{set: a.b, values: [1]}]\nmetrics:\n  - {name: p, max: g}\n",
       "dir/s.yaml:4: metrics[0].max: 'g' is not of the form component.variable or component.port"},
      {kHead + "vary: [{set: a.b, values: [1]}]\nmetrics:\n  - {name: p, max: g.y0}\n  - {name: p, min: g.y0}\n",
       "dir/s.yaml:5: duplicate metric name 'p' (first defined at dir/s.yaml:4)"},
      {kHead + "vary: [{set: a.b, values: [1]}]\n", "dir/s.yaml:1: sweep: no metrics and keep: metrics would keep nothing"},
      {kHead + "vary: [{set: a.b, values: [1]}]\n" + kMetric + "keep: some\n", "dir/s.yaml:4: keep must be 'metrics' or 'all', got 'some'"},
      {kHead + "stop: soon\nvary: [{set: a.b, values: [1]}]\n" + kMetric, "dir/s.yaml:2: stop must be a finite number, got 'soon'"},
      {kHead + "vary: [{set: a.b, values: [1]}]\n" + kMetric + "keep: all\nkeep: all\n", "dir/s.yaml:5"},  // duplicate key
  };
  for (const auto& [yaml, expected] : cases) EXPECT_THAT(errorOf(yaml), HasSubstr(expected)) << yaml;
}

TEST(SweepFile, CasesFileErrorsNameTheCsvLine) {
  const fs::path dir = scratchDir();
  const fs::path sweep = dir / "s.yaml";
  const std::string yaml = kHead + "vary:\n  - {cases: c.csv}\n" + kMetric;
  auto errorWith = [&](const std::string& csv) {
    writeFile(dir / "c.csv", csv);
    try {
      parseSweep(yaml, sweep);
    } catch (const HostError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string csv = (dir / "c.csv").string();
  EXPECT_THAT(errorWith("a.b,c.d\n1,2\n3\n"), HasSubstr(csv + ":3: 1 values for the 2 parameters of the header"));
  EXPECT_THAT(errorWith("a.b,c.d\n1,2\n3,x\n"), HasSubstr(csv + ":3: c.d: 'x' is not a finite number"));
  EXPECT_THAT(errorWith("a.b,cd\n1,2\n"), HasSubstr(csv + ":1: cases header: 'cd' is not a parameter name"));
  EXPECT_THAT(errorWith("a.b\n"), HasSubstr(sweep.string() + ":3: cases file '" + csv + "' has a header but no case"));
  EXPECT_THAT(errorWith(""), HasSubstr(sweep.string() + ":3: cases file '" + csv + "' is empty"));
}

TEST(SweepFile, LoadRefusesWhatIsNotAFile) {
  try {
    loadSweep("/nonexistent/s.yaml");
    ADD_FAILURE() << "a missing sweep file was read";
  } catch (const HostError& e) {
    EXPECT_THAT(e.what(), HasSubstr("sweep file '/nonexistent/s.yaml' does not exist"));
  }
}

// The studies in scenarios/sweeps read, expand and find their base scenarios (running them is for
// the user: a minute each).
TEST(SweepFile, ShippedStudiesAreValid) {
  const fs::path dir = fs::path(MECHSIM_SOURCE_DIR) / "scenarios" / "sweeps";
  const std::vector<std::pair<std::string, std::size_t>> studies = {
      {"rus6_kp_kd.yaml", 16}, {"rus6_workspace.yaml", 64}, {"humanoid_step.yaml", 9}};
  for (const auto& [file, cases] : studies) {
    const Sweep s = loadSweep(dir / file);
    EXPECT_EQ(expandCases(s).size(), cases) << file;
    EXPECT_TRUE(fs::is_regular_file(s.scenario)) << file << ": " << s.scenario;
    EXPECT_FALSE(s.metrics.empty()) << file;
  }
}

}  // namespace
}  // namespace mechsim::host::test
