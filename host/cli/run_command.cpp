#include <chrono>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>

#include "arguments.hpp"
#include "commands.hpp"
#include "mechsim/host/csv_writer.hpp"
#include "mechsim/host/diagram.hpp"
#include "mechsim/host/master.hpp"
#include "mechsim/host/output_guard.hpp"
#include "mechsim/host/replay.hpp"
#include "mechsim/host/scenario.hpp"
#include "mechsim/host/solver_summary.hpp"
#include "plugin_options.hpp"
#include "progress_bar.hpp"
#include "warning_log.hpp"

namespace mechsim::cli {

namespace {

const char* kHelp =
    "usage: mechsim run SCENARIO [-o FILE] [--threads N] [--stop T] [--set comp.param=value]...\n"
    "                   [--isolate] [--call-timeout S] [--animate FILE.html [--fps F]]\n"
    "                   [--plugin-path DIR]...\n"
    "\n"
    "Runs the scenario file SCENARIO (YAML, see host/README.md) and writes the recorded variables as CSV.\n"
    "\n"
    "  -o, --output FILE   results file (default: the scenario's `output`, else SCENARIO's name with .csv)\n"
    "  --threads N         worker threads for the step phase (default 2); results do not depend on N\n"
    "  --stop T            end the run at T s instead of the scenario's stop (a whole number of steps)\n"
    "  --set c.p=VALUE     override parameter p of component c (SI units; a key ending in _deg is in\n"
    "                      degrees; c.parameter_set=NAME selects a named parameter set); repeatable\n"
    "  --isolate           run every component in a worker process of its own (as `isolation: process`\n"
    "                      does for one): a component that crashes or hangs fails the run, not mechsim\n"
    "  --call-timeout S    an isolated component's call that takes more than S s fails the run and its\n"
    "                      worker is killed (default: no limit)\n"
    "  --plugin-path DIR   search DIR for plugins before MECHSIM_PLUGIN_PATH and the build's folder;\n"
    "                      repeatable\n"
    "  --animate FILE      also record what a 3D replay needs and write it as FILE, one self-contained\n"
    "                      HTML page (as `mechsim animate` does; --fps F frames per second, default 60)\n"
    "  --quiet             print errors only (no progress bar, warnings or summary)\n"
    "  --verbose           print every occurrence of a warning, and each component's share of the time\n"
    "\n"
    "At the end it prints a summary: simulated and wall time, real-time factor, the warnings per\n"
    "component (each distinct warning is printed once, when it first occurs), the plants' solver\n"
    "statistics.\n"
    "\n"
    "Exits 1 if the scenario is invalid or a component fails; the CSV then keeps every row before the\n"
    "failure.\n";

// FMU logger messages, whole lines even when two threads step FMUs.
void logFmuMessage(const fmi::FmuLogMessage& m) {
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  std::cerr << "mechsim run: FMU instance '" << m.instance << "' [" << toString(m.status)
            << (m.category.empty() ? "" : ", " + m.category) << "]: " << m.message << "\n";
}

}  // namespace

int runCommand(const std::vector<std::string>& argv) {
  Arguments args("run", argv);
  if (args.help()) {
    std::cout << kHelp;
    return 0;
  }
  const auto output = args.option("-o", "--output");
  const auto threads = args.option("--threads");
  const auto stop = args.option("--stop");
  const auto overrides = args.options("--set");
  const auto animate = args.option("--animate");
  host::ReplayOptions replay;
  if (const auto fps = args.option("--fps")) {
    if (!animate) args.fail("--fps is the frame rate of --animate's page");
    replay.fps = positiveNumber(args, "--fps", *fps);
  }
  const bool quiet = args.flag("--quiet"), verbose = args.flag("--verbose");
  host::IsolationOptions isolation;
  isolation.everyComponent = args.flag("--isolate");
  if (const auto timeout = args.option("--call-timeout")) isolation.callTimeout = positiveNumber(args, "--call-timeout", *timeout);
  if (quiet && verbose) args.fail("--quiet and --verbose exclude each other");
  const Verbosity verbosity = quiet ? Verbosity::quiet : verbose ? Verbosity::verbose : Verbosity::normal;
  host::RunOptions options;
  if (threads) options.threads = positiveInteger(args, "--threads", *threads);
  const auto path = searchPath(args);
  const std::string file = args.positionals(1, 1, "SCENARIO file")[0];
  const host::PluginRegistry plugins = loadPlugins(path, !quiet);

  host::Scenario scenario = host::loadScenario(file);
  if (stop) host::applyStop(scenario, *stop);
  for (const auto& o : overrides) host::applyOverride(scenario, o);
  std::optional<host::ReplaySetup> replaySetup;
  if (animate) {
    replaySetup = host::replaySetup(scenario, plugins);
    host::recordForReplay(scenario, *replaySetup, plugins);
  }
  host::Diagram diagram = host::Diagram::build(scenario, plugins, logFmuMessage, isolation);

  std::filesystem::path results = output ? *output : scenario.output;
  if (results.empty()) results = std::filesystem::path(file).stem().string() + ".csv";
  host::refuseOutputOverInputs("output", results, host::inputFiles(scenario, plugins));
  if (animate) host::refuseOutputOverInputs("--animate", *animate, host::inputFiles(scenario, plugins));
  host::CsvWriter csv(results);
  if (!quiet) options.progress = progressBar();
  WarningLog warnings(std::cerr, verbosity);
  options.warning = [&warnings](const host::RunWarning& w) { warnings.add(w); };
  options.timeComponents = verbose;
  host::RunStatistics statistics;
  const auto started = std::chrono::steady_clock::now();
  try {
    statistics = host::runDiagram(diagram, csv, options);
  } catch (const std::exception&) {
    if (options.progress) std::cerr << "\n";  // end the progress line
    std::cerr << "mechsim run: results up to the failure are in " << results.string() << " (" << warnings.summary()
              << ")\n";
    throw;
  }
  if (animate) host::writeReplayPage(*replaySetup, results, *animate, replay);  // every row is written
  if (quiet) return 0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const double simulated = scenario.experiment.stop - scenario.experiment.start;
  std::ostringstream line;
  line.precision(3);
  line << "mechsim run: " << simulated << " s simulated in " << wall << " s (" << simulated / wall
       << "x real time), " << statistics.steps << " steps; " << warnings.summary();
  std::cerr << line.str() << "\n";
  for (const std::string& s : host::solverSummary(diagram)) std::cerr << "mechsim run: " << s << "\n";
  if (verbose)
    for (std::size_t i = 0; i < statistics.componentSeconds.size(); ++i)
      std::cerr << "mechsim run: component '" << diagram.instances()[i].name << "': "
                << statistics.componentSeconds[i] << " s in its calls during the steps\n";
  std::cerr << "mechsim run: " << diagram.instances().size() << " components, " << diagram.recorded().size()
            << " recorded variables, results in " << results.string() << "\n";
  if (animate) std::cerr << "mechsim run: replay in " << *animate << "\n";
  if (options.threads > 1)
    std::cerr << "mechsim run: " << diagram.islands().size() << " independent part(s); " << statistics.parallelSteps
              << " of " << statistics.steps << " steps on more than one thread\n";
  return 0;
}

}  // namespace mechsim::cli
