#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "arguments.hpp"
#include "commands.hpp"
#include "mechsim/host/diagram.hpp"
#include "mechsim/host/error.hpp"
#include "mechsim/host/output_guard.hpp"
#include "mechsim/host/plot.hpp"
#include "mechsim/host/plot_ports.hpp"
#include "mechsim/host/sweep_plot.hpp"
#include "mechsim/host/sweep_results.hpp"
#include "plugin_options.hpp"

extern char** environ;

namespace mechsim::cli {

namespace {

const char* kHelp =
    "usage: mechsim plot RESULTS.csv [--scenario SCENARIO] [-o DIR] [--html FILE]\n"
    "                    [--set comp.param=value]... [--plugin-path DIR]...\n"
    "       mechsim plot SWEEP.h5 [--metric NAME]... [--x PARAM] [--by PARAM] [--heatmap] [-o DIR] [--html FILE]\n"
    "\n"
    "Draws PNG figures with gnuplot; the gnuplot script is kept next to them as RESULTS.gp.\n"
    "\n"
    "A run's results: one figure per port, RESULTS_<component>_<port>.png, with a panel per unit of its\n"
    "elements (a pose port: position in m and angles in rad) and time along the x axis. The ports are\n"
    "those of SCENARIO's components; recorded variables outside any port, and every column when no\n"
    "scenario is given, are drawn per component and unit (RESULTS_<component>_<unit>.png).\n"
    "\n"
    "A sweep's results (the HDF5 file of `mechsim sweep`): one figure per metric, SWEEP_<metric>.png, over\n"
    "the cases that are ok: the metric against PARAM on the x axis with a line per value of the --by\n"
    "parameter, or with --heatmap (or when --by takes more than 10 values) a heat map over the two.\n"
    "\n"
    "  -o, --output DIR   folder for the figures (default: the folder of the results); created if needed\n"
    "  --html FILE        also one self-contained page with every figure (the PNGs inside)\n"
    "  --scenario FILE    the scenario of the run, for its ports\n"
    "  --set c.p=VALUE    as for `mechsim run`: the parameters the run was given\n"
    "  --plugin-path DIR  search DIR for plugins first; repeatable\n"
    "  --metric NAME      a metric to draw; repeatable (default: every metric)\n"
    "  --x PARAM          the parameter along the x axis (default: the first varied parameter)\n"
    "  --by PARAM         a line per value of PARAM, or the heat map's y axis (default: the next parameter)\n"
    "  --heatmap          a heat map of each metric over --x and --by\n"
    "\n"
    "Needs gnuplot on PATH (Debian: apt-get install gnuplot-nox).\n";

// The first executable `name` on PATH, or empty.
std::filesystem::path findOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "");
  for (std::string folder; std::getline(folders, folder, ':');) {
    const auto candidate = std::filesystem::path(folder.empty() ? "." : folder) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

// Writes `script` to `file` and runs gnuplot on it.
void runGnuplot(const std::filesystem::path& gnuplot, const std::string& script, const std::filesystem::path& file) {
  {
    std::ofstream out(file);
    out << script;
    if (!out) throw host::HostError("cannot write gnuplot script '" + file.string() + "'");
  }
  std::string p = gnuplot.string(), s = file.string();
  char* argv[] = {p.data(), s.data(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, p.c_str(), nullptr, nullptr, argv, environ) != 0) throw host::HostError("cannot start " + p);
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) throw host::HostError("lost track of " + p);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw host::HostError("gnuplot failed (" + (WIFEXITED(status) ? "exit code " + std::to_string(WEXITSTATUS(status)) : "killed by a signal") +
                          ") on script '" + file.string() + "'");
}

void writePage(const std::filesystem::path& html, const std::string& title, const std::vector<host::PageFigure>& figures) {
  std::ofstream out(html);
  out << host::plotPage(title, figures);
  if (!out) throw host::HostError("cannot write the page '" + html.string() + "'");
  std::cout << html.string() << "\n";
}

// The figures of a run: returns what they are named by, for the page.
std::vector<host::PageFigure> drawRun(const std::filesystem::path& csv, const host::PortOfVariable& ports,
                                      const std::filesystem::path& gnuplot, const std::filesystem::path& dir) {
  const auto columns = host::readResultColumns(csv);
  for (const auto& c : columns)
    if (!c.hasFiniteValue) std::cerr << "mechsim plot: " << c.name << " has no finite value; left out\n";
  const auto figures = host::planFigures(columns, ports, csv, dir);
  if (figures.empty()) throw host::HostError(csv.string() + ": no column has a finite value; nothing to plot");
  runGnuplot(gnuplot, host::gnuplotScript(csv, figures), dir / (csv.stem().string() + ".gp"));
  std::vector<host::PageFigure> drawn;
  for (const auto& f : figures) drawn.push_back({f.title, f.image});
  return drawn;
}

std::vector<host::PageFigure> drawSweep(const std::filesystem::path& results, const host::SweepPlotRequest& request,
                                        const std::filesystem::path& gnuplot, const std::filesystem::path& dir) {
  const host::SweepTable table = host::readSweepTable(results);
  const host::SweepPlot plot = host::planSweepPlot(table, request, results, dir);
  if (plot.casesLeftOut > 0)
    std::cerr << "mechsim plot: " << plot.casesLeftOut << " of " << table.status.size()
              << " cases are failed or missing; left out\n";
  for (const auto& m : plot.emptyMetrics) std::cerr << "mechsim plot: metric " << m << " has no finite value in an ok case; left out\n";
  if (plot.figures.empty()) throw host::HostError(results.string() + ": no metric has a value to plot");
  std::string script;
  for (const auto& f : plot.figures) script += f.script;
  runGnuplot(gnuplot, script, dir / (results.stem().string() + ".gp"));
  std::vector<host::PageFigure> drawn;
  for (const auto& f : plot.figures) drawn.push_back({f.metric, f.image});
  return drawn;
}

}  // namespace

int plotCommand(const std::vector<std::string>& argv) {
  Arguments args("plot", argv);
  if (args.help()) {
    std::cout << kHelp;
    return 0;
  }
  const auto outDir = args.option("-o", "--output");
  const auto html = args.option("--html");
  const auto scenarioFile = args.option("--scenario");
  const auto overrides = args.options("--set");
  host::SweepPlotRequest request;
  request.metrics = args.options("--metric");
  request.x = args.option("--x").value_or("");
  request.by = args.option("--by").value_or("");
  request.heatmap = args.flag("--heatmap");
  const auto path = searchPath(args);
  const std::filesystem::path results = args.positionals(1, 1, "RESULTS file (.csv of a run or .h5 of a sweep)")[0];
  const bool sweep = host::isHdf5File(results);
  if (sweep && scenarioFile) args.fail("--scenario is for a run's results; " + results.string() + " is a sweep's HDF5 file");
  if (!sweep && (!request.metrics.empty() || !request.x.empty() || !request.by.empty() || request.heatmap))
    args.fail("--metric, --x, --by and --heatmap are for a sweep's HDF5 file; " + results.string() + " is not one");
  std::filesystem::path dir = outDir ? std::filesystem::path(*outDir) : results.parent_path();
  if (dir.empty()) dir = ".";

  host::PortOfVariable ports;
  if (scenarioFile) {
    const host::PluginRegistry plugins = loadPlugins(path);
    host::Scenario scenario = host::loadScenario(*scenarioFile);
    for (const auto& o : overrides) host::applyOverride(scenario, o);
    ports = host::portsOf(host::Diagram::build(scenario, plugins));
  } else if (!overrides.empty()) {
    args.fail("--set needs --scenario");
  }
  if (html) host::refuseOutputOverInputs("--html", *html, {{"the results", results}});
  const std::filesystem::path gnuplot = findOnPath("gnuplot");
  if (gnuplot.empty())
    throw host::HostError("gnuplot is not on PATH; install it (Debian: apt-get install gnuplot-nox) to plot");
  std::filesystem::create_directories(dir);

  const std::vector<host::PageFigure> figures =
      sweep ? drawSweep(results, request, gnuplot, dir) : drawRun(results, ports, gnuplot, dir);
  for (const auto& f : figures) std::cout << f.image.string() << "\n";
  if (html) writePage(*html, results.filename().string(), figures);
  return 0;
}

}  // namespace mechsim::cli
