// The `mechsim` binary: exit codes, messages, --help on every command, run/list/describe/plot.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "host_test_support.hpp"

namespace mechsim::host::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kPlugins = " --plugin-path '" + kFixtureDir.string() + "'";

const std::string kScenario =
    "experiment: {stop: 1, step: 0.05}\n"
    "components:\n"
    "  - {name: src, kind: fixture.source, parameters: {slope: 2, phase_deg: 30}}\n"
    "  - {name: b1, kind: fixture.busy, parameters: {work: 100}}\n"
    "  - {name: b2, kind: fixture.busy, parameters: {work: 100}}\n"
    "  - {name: g, kind: fixture.gain}\n"
    "connections: [src.y1 -> b1.u, src.y0 -> b2.u, src.out -> g.in]\n"
    "output: from_file.csv\n";

TEST(Cli, HelpOnEveryCommand) {
  const CommandResult top = runMechsim("--help");
  EXPECT_EQ(top.exitCode, 0);
  EXPECT_THAT(top.output, HasSubstr("run SCENARIO"));
  for (const char* command : {"run", "list", "describe", "plot", "animate", "sweep", "conformance"}) {
    const CommandResult r = runMechsim(std::string(command) + " --help");
    EXPECT_EQ(r.exitCode, 0) << command << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr(std::string("mechsim ") + command)) << command;
  }
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(runMechsim("").exitCode, 2);
  const CommandResult unknown = runMechsim("frobnicate");
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_THAT(unknown.output, HasSubstr("unknown command 'frobnicate'"));
  const CommandResult noFile = runMechsim("run");
  EXPECT_EQ(noFile.exitCode, 2);
  EXPECT_THAT(noFile.output, HasSubstr("missing SCENARIO file"));
  const CommandResult threads = runMechsim("run x.yaml --threads 0");
  EXPECT_EQ(threads.exitCode, 2);
  EXPECT_THAT(threads.output, HasSubstr("--threads needs a whole number"));
  EXPECT_EQ(runMechsim("list --bogus").exitCode, 2);
}

TEST(Cli, AnimateNeedsTheScenarioAndAMechanismToDraw) {
  const fs::path dir = scratchDir();
  const fs::path scenario = writeFile(dir / "s.yaml", kScenario);
  const CommandResult noScenario = runMechsim("animate '" + (dir / "r.csv").string() + "'" + kPlugins);
  EXPECT_EQ(noScenario.exitCode, 2);
  EXPECT_THAT(noScenario.output, HasSubstr("--scenario SCENARIO is needed"));
  const CommandResult fps = runMechsim("run '" + scenario.string() + "' --animate x.html --fps 0" + kPlugins);
  EXPECT_EQ(fps.exitCode, 2);
  EXPECT_THAT(fps.output, HasSubstr("--fps needs a positive number, got '0'"));
  // The fixture plugin's mechanism has no coordinates: no component of the scenario can be drawn.
  const CommandResult nothing =
      runMechsim("run '" + scenario.string() + "' -o '" + (dir / "r.csv").string() + "' --animate '" + (dir / "r.html").string() + "'" + kPlugins);
  EXPECT_EQ(nothing.exitCode, 1);
  EXPECT_THAT(nothing.output, HasSubstr("nothing to animate: no component outputs the joint coordinates of a mechanism"));
  EXPECT_FALSE(fs::exists(dir / "r.html"));
}

TEST(Cli, RunWritesCsvAndThreadCountDoesNotChangeIt) {
  const fs::path dir = scratchDir();
  const fs::path scenario = writeFile(dir / "s.yaml", kScenario);
  const CommandResult one = runMechsim("run '" + scenario.string() + "' --threads 1 -o '" + (dir / "one.csv").string() + "'" + kPlugins);
  ASSERT_EQ(one.exitCode, 0) << one.output;
  const CommandResult two = runMechsim("run '" + scenario.string() + "' --threads 2 -o '" + (dir / "two.csv").string() + "'" + kPlugins);
  ASSERT_EQ(two.exitCode, 0) << two.output;
  const std::string csv = readFile(dir / "one.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "time [s],src.y0 [m],src.y1 [m],b1.y [1],b2.y [1],g.y0 [m],g.y1 [m]");
  EXPECT_EQ(readLines(dir / "one.csv").size(), 22u);  // header + t = 0, 0.05, ..., 1
  EXPECT_EQ(csv, readFile(dir / "two.csv"));          // byte for byte: 17 digits round-trip doubles
  // Without -o the scenario's `output` is used, relative to the working directory.
  const CommandResult fromFile = runMechsim("run '" + scenario.string() + "'" + kPlugins, "cd '" + dir.string() + "' &&");
  ASSERT_EQ(fromFile.exitCode, 0) << fromFile.output;
  EXPECT_EQ(readFile(dir / "from_file.csv"), csv);
}

TEST(Cli, SetOverridesAParameter) {
  const fs::path dir = scratchDir();
  const fs::path scenario = writeFile(dir / "s.yaml", kScenario);
  const CommandResult r = runMechsim("run '" + scenario.string() + "' --set src.slope=-4 --set g.k=0.5 -o '" +
                                     (dir / "r.csv").string() + "'" + kPlugins);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  // Last row, t = 1: src.y0 = -4 * 1 and g.y0 = 0.5 * src.y0 (exact binary values).
  EXPECT_EQ(readLines(dir / "r.csv").back().substr(0, 5), "1,-4,");
  EXPECT_THAT(readLines(dir / "r.csv").back(), HasSubstr(",-2,"));
  const CommandResult bad = runMechsim("run '" + scenario.string() + "' --set nobody.k=1" + kPlugins);
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_THAT(bad.output, HasSubstr("--set nobody.k=1: no component 'nobody'"));
}

TEST(Cli, OutputNeverOverwritesTheScenarioOrAPlugin) {
  // The same file by device and inode: the name itself, a hard link and a symbolic link. The plugin
  // is a copy, so that a failure of this test cannot destroy the fixture.
  const fs::path dir = scratchDir();
  const fs::path scenario = writeFile(dir / "s.yaml", kScenario);
  fs::create_directories(dir / "plugins");
  const fs::path plugin = dir / "plugins" / kFixturePlugin.filename();
  fs::copy_file(kFixturePlugin, plugin);
  fs::create_hard_link(scenario, dir / "hard.csv");
  fs::create_symlink(plugin, dir / "soft.csv");
  const std::string plugins = " --plugin-path '" + (dir / "plugins").string() + "'";
  for (const auto& [output, role] : {std::pair<std::string, std::string>{"s.yaml", "is the scenario"},
                                     {"hard.csv", "is the scenario"},
                                     {"soft.csv", "is plugin 'host_fixture'"}}) {
    const CommandResult r = runMechsim("run '" + scenario.string() + "' -o '" + (dir / output).string() + "'" + plugins);
    EXPECT_EQ(r.exitCode, 1) << output;
    EXPECT_THAT(r.output, HasSubstr("output '" + (dir / output).string() + "' " + role)) << r.output;
  }
  EXPECT_EQ(readFile(scenario), kScenario);
  EXPECT_EQ(fs::file_size(plugin), fs::file_size(kFixturePlugin));
  const CommandResult fmu = runMechsim("export-fmu fixture.gain -o '" + (dir / "soft.csv").string() + "'" + plugins);
  EXPECT_EQ(fmu.exitCode, 1);
  EXPECT_THAT(fmu.output, HasSubstr("is plugin 'host_fixture'")) << fmu.output;
  EXPECT_EQ(fs::file_size(plugin), fs::file_size(kFixturePlugin));
}

// A scenario whose rows are wider than 4 KiB: `gains` gain blocks on one source, every output
// recorded (two per gain), over `stop` s in steps of 1 ms.
std::string wideScenario(int gains, double stop) {
  std::string yaml = "experiment: {stop: " + std::to_string(stop) + ", step: 0.001}\ncomponents:\n"
                     "  - {name: src, kind: fixture.source, parameters: {slope: 0.3333333333333333}}\n";
  std::string connections;
  for (int i = 0; i < gains; ++i) {
    yaml += "  - {name: g" + std::to_string(i) + ", kind: fixture.gain, parameters: {k: 0.1234567890123}}\n";
    connections += (connections.empty() ? "" : ", ") + std::string("src.out -> g") + std::to_string(i) + ".in";
  }
  return yaml + "connections: [" + connections + "]\n";
}

// Every line of `csv` ends with a newline and has as many fields as the header.
void expectOnlyCompleteRows(const fs::path& csv) {
  const std::string text = readFile(csv);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "the last row is torn";
  const auto lines = readLines(csv);
  const auto fields = [](const std::string& l) { return std::count(l.begin(), l.end(), ',') + 1; };
  for (std::size_t i = 1; i < lines.size(); ++i) ASSERT_EQ(fields(lines[i]), fields(lines[0])) << "row " << i;
}

TEST(Cli, WriteFailuresStopTheRunAtTheLastCompleteRow) {
  const fs::path dir = scratchDir();
  const fs::path scenario = writeFile(dir / "wide.yaml", wideScenario(100, 1.0));
  // A file-size limit of 64 KiB (ulimit -f counts 512-byte blocks): SIGXFSZ does not kill the run.
  const fs::path csv = dir / "limited.csv";
  const CommandResult limited =
      runMechsim("run '" + scenario.string() + "' --threads 1 -o '" + csv.string() + "'" + kPlugins, "ulimit -f 128 &&");
  EXPECT_EQ(limited.exitCode, 1) << limited.output;
  EXPECT_THAT(limited.output, HasSubstr("results file '" + csv.string() + "': writing the row at t = "));
  EXPECT_THAT(limited.output, HasSubstr("failed: File too large; the file ends at the last complete row"));
  EXPECT_LE(fs::file_size(csv), 128u * 512u);
  expectOnlyCompleteRows(csv);
  EXPECT_GT(readLines(csv).size(), 2u);
  // A full device fails at the header.
  const CommandResult full = runMechsim("run '" + scenario.string() + "' -o /dev/full" + kPlugins);
  EXPECT_EQ(full.exitCode, 1);
  EXPECT_THAT(full.output, HasSubstr("results file '/dev/full': writing the header failed: No space left on device"));
}

TEST(Cli, InvalidScenarioExitsWithOneNamingFileAndLine) {
  const fs::path dir = scratchDir();
  const fs::path scenario = writeFile(dir / "bad.yaml",
                                      "experiment: {stop: 1, step: 0.1}\n"
                                      "components:\n"
                                      "  - {name: a, kind: fixture.nope}\n");
  const CommandResult r = runMechsim("run '" + scenario.string() + "'" + kPlugins);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_THAT(r.output, HasSubstr(scenario.string() + ":3: component 'a': unknown component kind 'fixture.nope'"));
  EXPECT_EQ(runMechsim("run '" + (dir / "absent.yaml").string() + "'" + kPlugins).exitCode, 1);
}

TEST(Cli, FailingComponentExitsWithOneAndKeepsRowsBeforeTheFailure) {
  const fs::path dir = scratchDir();
  const fs::path scenario = writeFile(dir / "fail.yaml",
                                      "experiment: {stop: 2, step: 0.125}\n"
                                      "components:\n"
                                      "  - {name: f, kind: fixture.fail_at, parameters: {fail_time: 0.75}}\n");
  const CommandResult r = runMechsim("run '" + scenario.string() + "' -o '" + (dir / "r.csv").string() + "'" + kPlugins);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_THAT(r.output, HasSubstr("component 'f' (kind fixture.fail_at): doStep at t = 0.75 s"));
  const auto lines = readLines(dir / "r.csv");
  ASSERT_EQ(lines.size(), 8u);  // header + t = 0, 0.125, ..., 0.75
  EXPECT_EQ(lines.back(), "0.75,6");
}

TEST(Cli, ListShowsPluginsKindsAndLoadFailures) {
  const CommandResult r = runMechsim("list" + kPlugins + " --plugin-path '" + kBrokenDir.string() + "'");
  EXPECT_EQ(r.exitCode, 0) << r.output;  // load failures are reported, not fatal
  EXPECT_THAT(r.output, HasSubstr("host_fixture 0.1.0 (ABI " + std::to_string(kAbiMajor) + "." +
                                  std::to_string(kAbiMinor) + ", with mechanism)"));
  EXPECT_THAT(r.output, HasSubstr("    fixture.fail_at  fails the step starting at or after fail_time"));
  EXPECT_THAT(r.output, HasSubstr("load failures:"));
  EXPECT_THAT(r.output, HasSubstr("libmechsim_host_fixture_future_abi.so': plugin ABI version"));
}

TEST(Cli, WarnsOnceAboutAPluginFolderOthersCanWrite) {
  const fs::path folder = scratchDir() / "plugins";
  fs::create_directory(folder);
  fs::copy_file(kFixturePlugin, folder / kFixturePlugin.filename());
  fs::permissions(folder, fs::perms::others_write, fs::perm_options::add);
  const std::string twice = " --plugin-path '" + folder.string() + "' --plugin-path '" + folder.string() + "'";
  const CommandResult r = runMechsim("describe fixture.gain" + twice);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  const std::string warning = "mechsim: warning: plugin folder '" + folder.string() + "' is writable by every user";
  const auto first = r.output.find(warning);
  EXPECT_NE(first, std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(warning, first + 1), std::string::npos) << r.output;
  EXPECT_THAT(runMechsim("list" + twice).output, HasSubstr("warnings:\n  plugin folder '" + folder.string() + "'"));
}

TEST(Cli, RunGoesOnPastBrokenPlugins) {
  const fs::path dir = scratchDir();
  const fs::path scenario = writeFile(dir / "s.yaml", kScenario);
  const CommandResult r = runMechsim("run '" + scenario.string() + "' -o '" + (dir / "r.csv").string() + "'" + kPlugins +
                                     " --plugin-path '" + kBrokenDir.string() + "'");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("warning: plugin file"));
}

TEST(Cli, EveryCommandSurvivesPluginsThatCrashWhileLoading) {
  const fs::path dir = scratchDir();
  const fs::path scenario = writeFile(dir / "s.yaml", kScenario);
  const std::string crashing = kPlugins + " --plugin-path '" + kCrashingDir.string() + "'";
  for (const std::string& command :
       {"list" + crashing, "describe fixture.gain" + crashing,
        "run '" + scenario.string() + "' -o '" + (dir / "r.csv").string() + "'" + crashing,
        "export-fmu fixture.gain -o '" + (dir / "g.fmu").string() + "'" + crashing}) {
    const CommandResult r = runMechsim(command);
    EXPECT_EQ(r.exitCode, 0) << command << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr("libmechsim_host_crash_on_load.so': loading it crashed the probing process"))
        << command;
  }
}

TEST(Cli, RunSummaryCountsWarningsAndQuietAndVerboseDoWhatTheySay) {
  // The integrator of a unit ramp source (explicit Euler: x(t_n) = h² n (n − 1) / 2) passes 0.31 m in
  // the step to t = 0.85 s and warns in it and the 3 steps after, with the same message.
  const fs::path dir = scratchDir();
  const fs::path scenario = writeFile(dir / "w.yaml",
                                      "experiment: {stop: 1, step: 0.05}\n"
                                      "components:\n"
                                      "  - {name: src, kind: fixture.source, parameters: {slope: 1}}\n"
                                      "  - {name: i, kind: fixture.integrator, parameters: {warn_above: 0.31}}\n"
                                      "connections: [src.y0 -> i.u]\n");
  const std::string run = "run '" + scenario.string() + "' -o '" + (dir / "w.csv").string() + "'" + kPlugins;
  const auto count = [](const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  const CommandResult normal = runMechsim(run);
  ASSERT_EQ(normal.exitCode, 0) << normal.output;
  EXPECT_EQ(count(normal.output, "returned warning: fixture.integrator: doStep: x is above warn_above"), 1u)
      << normal.output;
  EXPECT_THAT(normal.output, HasSubstr("(further occurrences are counted, not printed)"));
  EXPECT_THAT(normal.output, HasSubstr("mechsim run: 1 s simulated in "));
  EXPECT_THAT(normal.output, HasSubstr("x real time), 20 steps; 4 warnings: i 4 (1 distinct)"));
  const CommandResult verbose = runMechsim(run + " --verbose");
  ASSERT_EQ(verbose.exitCode, 0) << verbose.output;
  EXPECT_EQ(count(verbose.output, "x is above warn_above"), 4u) << verbose.output;
  EXPECT_THAT(verbose.output, HasSubstr("mechsim run: component 'i': "));
  const CommandResult quiet = runMechsim(run + " --quiet");
  ASSERT_EQ(quiet.exitCode, 0) << quiet.output;
  EXPECT_EQ(quiet.output, "");
  EXPECT_EQ(runMechsim(run + " --quiet --verbose").exitCode, 2);
}

TEST(Cli, DescribeShowsVariablesAndPorts) {
  const CommandResult r = runMechsim("describe fixture.gain" + kPlugins);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("fixture.gain: out = k * in, direct feedthrough"));
  EXPECT_THAT(r.output, HasSubstr("causality"));
  EXPECT_THAT(r.output, HasSubstr("y1    Float64  output     continuous   m     0      k * u1       u1\n"));
  EXPECT_THAT(r.output, HasSubstr("in    input      2      u0, u1"));
  // Every type, an Enumeration with its items and its start as an item name.
  const CommandResult typed = runMechsim("describe fixture.typed" + kPlugins);
  ASSERT_EQ(typed.exitCode, 0) << typed.output;
  EXPECT_THAT(typed.output, HasSubstr("mode       Enumeration (slow, fast)  parameter  fixed"));
  EXPECT_THAT(typed.output, HasSubstr("slow   mode_out unless mode_in is connected"));
  EXPECT_THAT(typed.output, HasSubstr("enabled    Boolean "));
  EXPECT_THAT(typed.output, HasSubstr("label      String "));
  EXPECT_THAT(typed.output, HasSubstr("count      Int64 "));
  const CommandResult unknown = runMechsim("describe fixture.nope" + kPlugins);
  EXPECT_EQ(unknown.exitCode, 1);
  EXPECT_THAT(unknown.output, HasSubstr("unknown component kind 'fixture.nope'"));
}

TEST(Cli, PlotWritesPngFigures) {
  const fs::path dir = scratchDir();
  const fs::path scenario = writeFile(dir / "s.yaml", kScenario);
  ASSERT_EQ(runMechsim("run '" + scenario.string() + "' -o '" + (dir / "r.csv").string() + "'" + kPlugins).exitCode, 0);
  const CommandResult r = runMechsim("plot '" + (dir / "r.csv").string() + "' -o '" + (dir / "fig").string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* png : {"r_src_m.png", "r_b1_1.png", "r_b2_1.png", "r_g_m.png"}) {
    const std::string bytes = readFile(dir / "fig" / png);
    ASSERT_GE(bytes.size(), 8u) << png;
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << png;  // PNG signature: \x89 P N G
  }
}

TEST(Cli, PlotWithTheScenarioDrawsAFigurePerPortAndAPageOfThemAll) {
  const fs::path dir = scratchDir();
  const fs::path scenario = writeFile(dir / "s.yaml", kScenario);
  ASSERT_EQ(runMechsim("run '" + scenario.string() + "' -o '" + (dir / "r.csv").string() + "'" + kPlugins).exitCode, 0);
  const CommandResult r = runMechsim("plot '" + (dir / "r.csv").string() + "' --scenario '" + scenario.string() +
                                     "' --html '" + (dir / "r.html").string() + "'" + kPlugins);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  // src and g have the ports out; fixture.busy's output is in no port.
  for (const char* png : {"r_src_out.png", "r_b1_1.png", "r_b2_1.png", "r_g_out.png"})
    EXPECT_EQ(readFile(dir / png).substr(0, 4), "\x89PNG") << png;
  EXPECT_FALSE(fs::exists(dir / "r_src_m.png"));
  const std::string page = readFile(dir / "r.html");
  EXPECT_THAT(page, HasSubstr("<a href=\"#figure3\">g.out</a>"));
  // Four PNG images inline; the page needs no other file.
  std::size_t images = 0;
  for (auto at = page.find("src=\"data:image/png;base64,iVBORw0KGgo"); at != std::string::npos;  // the PNG signature
       at = page.find("src=\"data:image/png;base64,iVBORw0KGgo", at + 1))
    ++images;
  EXPECT_EQ(images, 4u);
  // Plot options of the other kind of results file are refused.
  const CommandResult wrong = runMechsim("plot '" + (dir / "r.csv").string() + "' --heatmap");
  EXPECT_EQ(wrong.exitCode, 2);
  EXPECT_THAT(wrong.output, HasSubstr("--heatmap are for a sweep's HDF5 file"));
  const CommandResult over = runMechsim("plot '" + (dir / "r.csv").string() + "' --html '" + (dir / "r.csv").string() + "'");
  EXPECT_EQ(over.exitCode, 1);
  EXPECT_THAT(over.output, HasSubstr("the results"));
}

TEST(Cli, PlotWithoutGnuplotFailsClearly) {
  const fs::path dir = scratchDir();
  writeFile(dir / "r.csv", "time [s],a.x [m]\n0,1\n");
  const CommandResult r = runMechsim("plot '" + (dir / "r.csv").string() + "'", "PATH=/nonexistent");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_THAT(r.output, HasSubstr("gnuplot is not on PATH"));
}

TEST(Cli, ProgressBarOnlyOnATerminal) {
  // Under ctest stderr is a pipe: no carriage-return progress line may appear in the output.
  const fs::path dir = scratchDir();
  const fs::path scenario = writeFile(dir / "s.yaml", kScenario);
  const CommandResult r = runMechsim("run '" + scenario.string() + "' -o '" + (dir / "r.csv").string() + "'" + kPlugins);
  EXPECT_THAT(r.output, Not(HasSubstr("\r[")));
}

}  // namespace
}  // namespace mechsim::host::test
