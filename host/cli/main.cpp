// mechsim: runs co-simulation scenarios of plugin components (see host/README.md).
#include <csignal>
#include <exception>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"

namespace {

const char* kUsage =
    "usage: mechsim COMMAND [ARGS] (every command takes --help)\n"
    "\n"
    "commands:\n"
    "  run SCENARIO [-o FILE] [--threads N] [--set comp.param=value]... [--plugin-path DIR]...\n"
    "                       run a scenario file and write its results as CSV\n"
    "  list [--plugin-path DIR]...\n"
    "                       plugins found on the search path, their versions and component kinds\n"
    "  describe KIND|FILE.fmu [--plugin-path DIR]...\n"
    "                       the variables and ports of a component kind or an FMU\n"
    "  sweep SWEEP [--jobs N] [--summary-csv FILE] [--slurm [--array-size K] [--wait]]\n"
    "                       run a parameter study (many variants of a scenario), results as HDF5\n"
    "  plot RESULTS.csv [-o DIR]\n"
    "                       PNG figures of a results file (needs gnuplot)\n"
    "  animate RESULTS.csv --scenario SCENARIO [-o FILE]\n"
    "                       a 3D replay of a run as one self-contained HTML page\n"
    "  conformance PLUGIN [--kind KIND] [--junit FILE]\n"
    "                       check a plugin against the mechsim contracts\n"
    "  export-fmu KIND -o FILE.fmu [--fmi-version 3|2] [--parameter-set NAME] [--set p=value]...\n"
    "                       write a component kind as an FMI Co-Simulation FMU\n"
    "\n"
    "plugin search path: --plugin-path folders, then MECHSIM_PLUGIN_PATH (colon separated), then the\n"
    "build's plugin folder.\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace mechsim::cli;
  // A file-size limit (ulimit -f) must not kill the run: a write beyond it then fails with EFBIG,
  // which the results writer reports, keeping every complete row.
  std::signal(SIGXFSZ, SIG_IGN);
  const std::vector<std::string> all(argv + 1, argv + argc);
  if (all.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  if (all[0] == "--help" || all[0] == "-h" || all[0] == "help") {
    std::cout << kUsage;
    return 0;
  }
  const std::map<std::string, int (*)(const std::vector<std::string>&)> commands = {
      {"run", &runCommand}, {"list", &listCommand}, {"describe", &describeCommand},
      {"plot", &plotCommand}, {"animate", &animateCommand}, {"sweep", &sweepCommand}, {"conformance", &conformanceCommand},
      {"export-fmu", &exportFmuCommand}};
  const auto command = commands.find(all[0]);
  if (command == commands.end()) {
    std::cerr << "mechsim: unknown command '" << all[0] << "'\n\n" << kUsage;
    return 2;
  }
  try {
    return command->second({all.begin() + 1, all.end()});
  } catch (const UsageError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mechsim " << all[0] << ": error: " << e.what() << "\n";
    return 1;
  }
}
