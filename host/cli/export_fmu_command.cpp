#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "mechsim/fmi/fmu_export.hpp"
#include "mechsim/host/output_guard.hpp"
#include "plugin_options.hpp"

namespace mechsim::cli {

namespace {

const char* kHelp =
    "usage: mechsim export-fmu KIND -o FILE.fmu [--fmi-version 3|2] [--parameter-set NAME] [--set p=VALUE]...\n"
    "                          [--plugin-path DIR]...\n"
    "\n"
    "Writes component kind KIND as a self-contained FMI Co-Simulation FMU for x86_64 Linux (fmi/README.md):\n"
    "the plugin and the libraries it needs beyond the C/C++ runtime travel inside the FMU.\n"
    "\n"
    "  -o, --output FILE     the FMU to write (replaced if it exists)\n"
    "  --fmi-version 3|2     FMI 3.0 (default) or FMI 2.0\n"
    "  --parameter-set NAME  a named parameter set of the kind's plugin\n"
    "  --set p=VALUE         parameter (or input start value) p, in SI units; repeatable. These values\n"
    "                        become the start values in modelDescription.xml\n"
    "  --plugin-path DIR     search DIR for plugins before MECHSIM_PLUGIN_PATH and the build's folder;\n"
    "                        repeatable\n";

}  // namespace

int exportFmuCommand(const std::vector<std::string>& argv) {
  Arguments args("export-fmu", argv);
  if (args.help()) {
    std::cout << kHelp;
    return 0;
  }
  fmi::ExportOptions options;
  const auto output = args.option("-o", "--output");
  if (const auto version = args.option("--fmi-version")) {
    if (*version != "3" && *version != "2") args.fail("--fmi-version " + *version + ": must be 3 or 2");
    options.fmiVersion = *version == "3" ? 3 : 2;
  }
  options.parameterSet = args.option("--parameter-set");
  options.assignments = args.options("--set");
  const auto path = searchPath(args);
  options.kind = args.positionals(1, 1, "component KIND")[0];
  if (!output) args.fail("missing -o FILE.fmu");
  options.output = *output;
  options.binaryFolder = MECHSIM_FMU_BINARY_DIR;
  const host::PluginRegistry plugins = loadPlugins(path);
  host::refuseOutputOverInputs("-o", options.output, host::inputFiles(plugins));
  const fmi::ExportResult result = fmi::exportFmu(plugins, options);
  std::cerr << "mechsim export-fmu: " << options.kind << " -> " << options.output.string() << " (FMI "
            << options.fmiVersion << ".0 Co-Simulation, model identifier " << result.modelIdentifier << ", "
            << result.bundledLibraries.size() << " bundled librar" << (result.bundledLibraries.size() == 1 ? "y" : "ies")
            << ")\n";
  return 0;
}

}  // namespace mechsim::cli
