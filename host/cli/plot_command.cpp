#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "arguments.hpp"
#include "commands.hpp"
#include "mechsim/host/error.hpp"
#include "mechsim/host/plot.hpp"

extern char** environ;

namespace mechsim::cli {

namespace {

const char* kHelp =
    "usage: mechsim plot RESULTS.csv [-o DIR]\n"
    "\n"
    "Draws PNG figures of a results file with gnuplot: one figure per component and unit, time on the\n"
    "x axis, the unit on the y axis, named RESULTS_<component>_<unit>.png. The gnuplot script is kept\n"
    "next to them as RESULTS.gp.\n"
    "\n"
    "  -o, --output DIR   folder for the figures (default: the folder of RESULTS.csv); created if needed\n"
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

int runProgram(const std::filesystem::path& program, const std::filesystem::path& script) {
  std::string p = program.string(), s = script.string();
  char* argv[] = {p.data(), s.data(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, p.c_str(), nullptr, nullptr, argv, environ) != 0)
    throw host::HostError("cannot start " + p);
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) throw host::HostError("lost track of " + p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace

int plotCommand(const std::vector<std::string>& argv) {
  Arguments args("plot", argv);
  if (args.help()) {
    std::cout << kHelp;
    return 0;
  }
  const auto outDir = args.option("-o", "--output");
  const std::filesystem::path csv = args.positionals(1, 1, "RESULTS.csv file")[0];
  const std::filesystem::path dir = outDir ? std::filesystem::path(*outDir) : csv.parent_path();

  const auto columns = host::readResultColumns(csv);
  for (const auto& c : columns)
    if (!c.hasFiniteValue) std::cerr << "mechsim plot: " << c.name << " has no finite value; left out\n";
  const auto figures = host::planFigures(columns, csv, dir.empty() ? "." : dir);
  if (figures.empty()) throw host::HostError(csv.string() + ": no column has a finite value; nothing to plot");
  const std::filesystem::path gnuplot = findOnPath("gnuplot");
  if (gnuplot.empty())
    throw host::HostError("gnuplot is not on PATH; install it (Debian: apt-get install gnuplot-nox) to plot");
  if (!dir.empty()) std::filesystem::create_directories(dir);
  const auto script = (dir.empty() ? std::filesystem::path(".") : dir) / (csv.stem().string() + ".gp");
  {
    std::ofstream out(script);
    out << host::gnuplotScript(csv, figures);
    if (!out) throw host::HostError("cannot write gnuplot script '" + script.string() + "'");
  }
  if (const int code = runProgram(gnuplot, script); code != 0)
    throw host::HostError("gnuplot failed (exit code " + std::to_string(code) + ") on script '" + script.string() + "'");
  for (const auto& f : figures) std::cout << f.png.string() << "\n";
  return 0;
}

}  // namespace mechsim::cli
