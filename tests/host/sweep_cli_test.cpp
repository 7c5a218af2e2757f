// `mechsim sweep` end to end with the fixture plugins: every case in its own process, the metrics
// against hand-computed values read back from the HDF5 file with the C API, the same results with 1
// and 2 jobs, a case that fails and one that crashes recorded as failed while the others run,
// resume, --task/--of shares and --collect.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "host_test_support.hpp"
#include "mechsim/host/sweep_results.hpp"
#include "sweep_hdf5_reader.hpp"

namespace mechsim::host::test {
namespace {

using ::testing::HasSubstr;

const std::string kPlugins = " --plugin-path '" + kFixtureDir.string() + "'";

// y0 = k * slope * t and y1 = k * sin(t + phase) on t = 0, 0.25, ..., 1.
const std::string kBase =
    "experiment: {stop: 1, step: 0.25}\n"
    "components:\n"
    "  - {name: src, kind: fixture.source, parameters: {slope: 1, phase: 0.3}}\n"
    "  - {name: g, kind: fixture.gain, parameters: {k: 1}}\n"
    "  - {name: f, kind: fixture.fail_at, parameters: {fail_time: 10, crash_time: 10}}\n"
    "connections: [src.out -> g.in]\n"
    "record: [src.y0]\n";

struct SweepRun {
  fs::path dir, output;
  CommandResult result;
};

SweepRun runSweep(const std::string& sweepYaml, const std::string& options, const fs::path& dir) {
  writeFile(dir / "base.yaml", kBase);
  const fs::path file = writeFile(dir / "s.yaml", sweepYaml);
  return {dir, dir / "r.h5", runMechsim("sweep '" + file.string() + "' " + options + kPlugins, "cd '" + dir.string() + "' &&")};
}

// 3 x 2 cases; final g.y0 = k slope, its integral over [0, 1] k slope / 2 (the trapezoidal rule is
// exact on a line), and the port g.out's max_abs |k slope| (slope >= 1 > |sin|).
const std::string kGridSweep =
    "scenario: base.yaml\n"
    "vary:\n"
    "  - {set: src.slope, values: [1, 2, 3]}\n"
    "  - {set: g.k, linspace: [0.5, -1, 2]}\n"
    "metrics:\n"
    "  - {name: final_y, final: g.y0}\n"
    "  - {name: area, integral: g.y0}\n"
    "  - {name: peak, max_abs: g.out}\n"
    "keep: all\n"
    "output: r.h5\n";

TEST(SweepCli, MetricsOfEveryCaseInTheHdf5File) {
  const SweepRun run = runSweep(kGridSweep, "--jobs 2 --summary-csv summary.csv", scratchDir());
  ASSERT_EQ(run.result.exitCode, 0) << run.result.output;
  EXPECT_THAT(run.result.output, HasSubstr("6 cases: 6 ok, 0 failed, 0 without a result"));
  const Hdf5Reader h5(run.output);
  ASSERT_TRUE(h5.open());
  EXPECT_EQ(h5.column("case"), (std::vector<double>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(h5.column("src.slope"), (std::vector<double>{1, 1, 2, 2, 3, 3}));
  EXPECT_EQ(h5.column("g.k"), (std::vector<double>{0.5, -1, 0.5, -1, 0.5, -1}));
  EXPECT_EQ(h5.textColumn("status"), std::vector<std::string>(6, "ok"));
  const std::vector<double> slope = h5.column("src.slope"), k = h5.column("g.k");
  const std::vector<double> final = h5.column("final_y"), area = h5.column("area"), peak = h5.column("peak");
  ASSERT_EQ(final.size(), 6u);
  for (std::size_t c = 0; c < 6; ++c) {
    // Multiples of 1/8 times multiples of 1/4: exact in binary, hence EXPECT_EQ.
    EXPECT_EQ(final[c], k[c] * slope[c]) << c;
    EXPECT_EQ(area[c], k[c] * slope[c] / 2) << c;
    EXPECT_EQ(peak[c], std::abs(k[c] * slope[c])) << c;
  }
  for (double w : h5.column("wall_time")) EXPECT_GT(w, 0.0);
  EXPECT_EQ(h5.text("/sweep_text"), kGridSweep);
  EXPECT_EQ(h5.text("/scenario_text"), kBase);
  EXPECT_EQ(h5.attribute("/", "format"), "mechsim sweep results 1");
  // keep: all: the series of case 3 (slope 2, k = -1), with their units.
  EXPECT_EQ(h5.doubles("/series/case_000003/time"), (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  EXPECT_EQ(h5.doubles("/series/case_000003/g.y0"), (std::vector<double>{0, -0.5, -1, -1.5, -2}));
  EXPECT_EQ(h5.attribute("/series/case_000003/g.y0", "unit"), "m");
  EXPECT_EQ(h5.attribute("/series/case_000003/time", "unit"), "s");
  EXPECT_TRUE(h5.exists("/series/case_000003/src.y0"));  // the scenario's own record list
  const std::vector<std::string> csv = readLines(run.dir / "summary.csv");
  ASSERT_EQ(csv.size(), 7u);
  EXPECT_EQ(csv[0], "case,src.slope,g.k,status,message,wall_time [s],final_y,area,peak");
  EXPECT_EQ(csv[4].substr(0, 11), "3,2,-1,ok,,");
  EXPECT_EQ(csv[4].substr(csv[4].size() - 8), ",-2,-1,2");
}

// The table without its wall times (which differ from run to run).
std::vector<std::string> withoutWallTime(const fs::path& csv) {
  std::vector<std::string> lines;
  for (const std::string& line : readLines(csv)) {
    std::stringstream in(line);
    std::string out;
    std::size_t column = 0;
    for (std::string f; std::getline(in, f, ',');)
      if (column++ != 5) out += f + ",";  // 5: wall_time
    lines.push_back(out);
  }
  return lines;
}

TEST(SweepCli, PlotReadsTheCasesTableAndDrawsAFigurePerMetric) {
  const fs::path dir = scratchDir();
  const SweepRun run = runSweep(kGridSweep, "", dir);
  ASSERT_EQ(run.result.exitCode, 0) << run.result.output;
  // The table read back by the host agrees with the test's own reader of the HDF5 C API.
  const SweepTable table = readSweepTable(run.output);
  const Hdf5Reader h5(run.output);
  EXPECT_EQ(table.parameters, (std::vector<std::string>{"src.slope", "g.k"}));
  EXPECT_EQ(table.metrics, (std::vector<std::string>{"final_y", "area", "peak"}));
  EXPECT_EQ(table.parameterValues[1], h5.column("g.k"));
  EXPECT_EQ(table.metricValues[2], h5.column("peak"));
  EXPECT_EQ(table.status, h5.textColumn("status"));
  EXPECT_THAT(table.metricDefinitions[1], HasSubstr("integral g.y0 (" + (dir / "s.yaml").string() + ":7)"));

  const CommandResult plot = runMechsim("plot '" + run.output.string() + "' --heatmap --html '" + (dir / "p.html").string() + "'");
  ASSERT_EQ(plot.exitCode, 0) << plot.output;
  for (const char* png : {"r_final_y.png", "r_area.png", "r_peak.png"})
    EXPECT_EQ(readFile(dir / png).substr(0, 4), "\x89PNG") << png;
  EXPECT_THAT(readFile(dir / "r.gp"), HasSubstr("with image"));
  EXPECT_THAT(readFile(dir / "p.html"), HasSubstr("<h2 id=\"figure2\">peak</h2>"));
  const CommandResult unknown = runMechsim("plot '" + run.output.string() + "' --metric nope");
  EXPECT_EQ(unknown.exitCode, 1);
  EXPECT_THAT(unknown.output, HasSubstr("the sweep has no metric 'nope' (metrics: final_y, area, peak)"));
  // An HDF5 file that is not a sweep's results.
  const CommandResult record = runMechsim("plot '" + (dir / "r.h5.cases" / fs::directory_iterator(dir / "r.h5.cases")->path().filename()).string() + "'");
  EXPECT_EQ(record.exitCode, 1);
  EXPECT_THAT(record.output, HasSubstr("not a mechsim sweep results file"));
}

TEST(SweepCli, OneAndTwoJobsGiveTheSameResults) {
  const std::string sweep =
      "scenario: base.yaml\n"
      "vary:\n"
      "  - {set: src.phase_deg, linspace: [0, 170, 5]}\n"
      "  - {set: g.k, normal: [1, 0.3]}\n"
      "samples: 2\n"
      "seed: 4\n"
      "metrics:\n"
      "  - {name: rms_y1, rms: g.y1}\n"
      "  - {name: mean_out, mean: g.out}\n"
      "output: r.h5\n";
  const fs::path dir = scratchDir();
  fs::create_directories(dir / "one");
  fs::create_directories(dir / "two");
  const SweepRun one = runSweep(sweep, "--jobs 1 --summary-csv t.csv", dir / "one");
  ASSERT_EQ(one.result.exitCode, 0) << one.result.output;
  const SweepRun two = runSweep(sweep, "--jobs 2 --summary-csv t.csv", dir / "two");
  ASSERT_EQ(two.result.exitCode, 0) << two.result.output;
  EXPECT_EQ(readLines(one.dir / "t.csv").size(), 11u);
  EXPECT_EQ(withoutWallTime(one.dir / "t.csv"), withoutWallTime(two.dir / "t.csv"));
}

TEST(SweepCli, FailingAndCrashingCasesAreRecordedAndTheOthersRun) {
  const fs::path dir = scratchDir();
  writeFile(dir / "c.csv", "f.fail_time,f.crash_time\n10,10\n0.5,10\n10,0.5\n");
  const SweepRun run = runSweep(
      "scenario: base.yaml\nvary:\n  - {cases: c.csv}\n  - {set: g.k, values: [1, 2]}\n"
      "metrics: [{name: y, final: g.y0}]\noutput: r.h5\n",
      "--jobs 2 --summary-csv t.csv", dir);
  ASSERT_EQ(run.result.exitCode, 0) << run.result.output;
  EXPECT_THAT(run.result.output, HasSubstr("6 cases: 2 ok, 4 failed, 0 without a result"));
  const Hdf5Reader h5(run.output);
  EXPECT_EQ(h5.textColumn("status"), (std::vector<std::string>{"ok", "ok", "failed", "failed", "failed", "failed"}));
  const std::vector<std::string> message = h5.textColumn("message");
  ASSERT_EQ(message.size(), 6u);
  EXPECT_EQ(message[0], "");
  EXPECT_THAT(message[2], HasSubstr("component 'f' (kind fixture.fail_at): doStep at t = 0.5 s"));
  EXPECT_THAT(message[2], HasSubstr("fixture fails as asked"));
  EXPECT_THAT(message[4], HasSubstr("the case's process was killed by signal 6"));
  EXPECT_EQ(h5.column("y")[1], 2.0);
  EXPECT_TRUE(std::isnan(h5.column("y")[4]));
}

TEST(SweepCli, ResumeSharesAndCollect) {
  const fs::path dir = scratchDir();
  const SweepRun first = runSweep(kGridSweep, "--task 1 --of 2", dir);
  ASSERT_EQ(first.result.exitCode, 0) << first.result.output;
  EXPECT_THAT(first.result.output, HasSubstr("3 cases, 0 with results already, 3 to run"));
  // Cases 1, 3, 5 have results; collecting now marks the others missing and exits 1.
  const SweepRun partial = runSweep(kGridSweep, "--collect", dir);
  EXPECT_EQ(partial.result.exitCode, 1) << partial.result.output;
  EXPECT_EQ(Hdf5Reader(partial.output).textColumn("status"),
            (std::vector<std::string>{"missing", "ok", "missing", "ok", "missing", "ok"}));
  const SweepRun rest = runSweep(kGridSweep, "--jobs 2", dir);
  ASSERT_EQ(rest.result.exitCode, 0) << rest.result.output;
  EXPECT_THAT(rest.result.output, HasSubstr("6 cases, 3 with results already, 3 to run"));
  const SweepRun again = runSweep(kGridSweep, "", dir);
  EXPECT_THAT(again.result.output, HasSubstr("6 cases, 6 with results already, 0 to run"));
  EXPECT_EQ(Hdf5Reader(again.output).textColumn("status"), std::vector<std::string>(6, "ok"));
  // A changed base scenario is a new study: its hashes differ, every case runs again.
  writeFile(dir / "base2.yaml", kBase + "# changed\n");
  std::string changed = kGridSweep;
  changed.replace(changed.find("base.yaml"), 9, "base2.yaml");
  writeFile(dir / "s.yaml", changed);
  const CommandResult other = runMechsim("sweep s.yaml" + kPlugins, "cd '" + dir.string() + "' &&");
  EXPECT_THAT(other.output, HasSubstr("6 cases, 0 with results already, 6 to run"));
}

TEST(SweepCli, InvalidSweepStopsBeforeAnyCase) {
  const fs::path dir = scratchDir();
  const SweepRun run = runSweep("scenario: base.yaml\nvary:\n  - {set: g.gain, values: [1]}\nmetrics: [{name: y, final: g.y0}]\n",
                                "", dir);
  EXPECT_EQ(run.result.exitCode, 1);
  EXPECT_THAT(run.result.output, HasSubstr("s.yaml:3: vary: 'g.gain': component 'g' (kind fixture.gain) has no parameter 'gain'"));
  EXPECT_FALSE(fs::exists(dir / "s.h5.cases"));
  const SweepRun metric = runSweep("scenario: base.yaml\nvary:\n  - {set: g.k, values: [1]}\nmetrics: [{name: y, final: g.z}]\n",
                                   "", dir);
  EXPECT_EQ(metric.result.exitCode, 1);
  EXPECT_THAT(metric.result.output, HasSubstr("s.yaml:4: record 'g.z': component 'g' (kind fixture.gain) has no variable or port 'z'"));
  const SweepRun usage = runSweep(kGridSweep, "--task 2 --of 2", dir);
  EXPECT_EQ(usage.result.exitCode, 2);
  EXPECT_THAT(usage.result.output, HasSubstr("--task needs a whole number from 0 to 1, got '2'"));
  const SweepRun wait = runSweep(kGridSweep, "--wait", dir);
  EXPECT_EQ(wait.result.exitCode, 2);
  EXPECT_THAT(wait.result.output, HasSubstr("--array-size, --partition, --time and --wait are options of --slurm"));
}

}  // namespace
}  // namespace mechsim::host::test
