#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "plugin_options.hpp"

namespace mechsim::cli {

namespace {

const char* kHelp =
    "usage: mechsim list [--plugin-path DIR]...\n"
    "\n"
    "Lists the plugins on the search path (--plugin-path folders, then MECHSIM_PLUGIN_PATH, then the\n"
    "build's plugin folder) with their version, ABI version, file and component kinds, and every plugin\n"
    "file that could not be loaded, with the reason. Load failures do not change the exit code.\n";

}  // namespace

int listCommand(const std::vector<std::string>& argv) {
  Arguments args("list", argv);
  if (args.help()) {
    std::cout << kHelp;
    return 0;
  }
  const auto path = searchPath(args);
  args.positionals(0, 0, "");
  const host::PluginRegistry plugins = loadPlugins(path, false);
  std::cout << "search path:\n";
  for (const auto& p : path) std::cout << "  " << p.string() << "\n";
  std::cout << "plugins:\n";
  if (plugins.plugins().empty()) std::cout << "  (none)\n";
  for (const auto& p : plugins.plugins()) {
    std::cout << "  " << p->name() << " " << p->version() << " (ABI " << p->abiMajor() << "." << p->abiMinor()
              << (p->hasMechanism() ? ", with mechanism" : "") << ")  " << p->file().string() << "\n";
    for (std::uint32_t i = 0; i < p->descriptor().kindCount; ++i) {
      const ComponentKind& k = p->descriptor().kinds[i];
      std::cout << "    " << k.name << (k.description ? std::string("  ") + k.description : "") << "\n";
    }
  }
  if (!plugins.warnings().empty()) {
    std::cout << "warnings:\n";
    for (const auto& w : plugins.warnings()) std::cout << "  " << w << "\n";
  }
  if (!plugins.failures().empty()) {
    std::cout << "load failures:\n";
    for (const auto& f : plugins.failures()) std::cout << "  " << f.reason << "\n";
  }
  return 0;
}

}  // namespace mechsim::cli
