#include <algorithm>
#include <iostream>
#include <sstream>

#include "arguments.hpp"
#include "commands.hpp"
#include "mechsim/host/variable_lookup.hpp"
#include "plugin_options.hpp"

namespace mechsim::cli {

namespace {

const char* kHelp =
    "usage: mechsim describe KIND [--plugin-path DIR]...\n"
    "\n"
    "Prints the variables of component kind KIND (value reference, name, causality, variability, unit,\n"
    "start value, description, and for outputs the inputs they depend on at the same instant) and its\n"
    "ports.\n";

void printTable(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& r : rows)
    for (std::size_t c = 0; c < r.size(); ++c) {
      if (width.size() <= c) width.push_back(0);
      width[c] = std::max(width[c], r[c].size());
    }
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t c = 0; c < r.size(); ++c)
      line += c + 1 == r.size() ? r[c] : r[c] + std::string(width[c] - r[c].size() + 2, ' ');
    line.erase(line.find_last_not_of(' ') + 1);  // an empty last column leaves no trailing blanks
    std::cout << "  " << line << "\n";
  }
}

std::string names(const ComponentInfo& info, const std::vector<ValueRef>& refs) {
  std::string list;
  for (ValueRef r : refs) {
    const VariableInfo* v = host::findVariable(info, r);
    list += (list.empty() ? "" : ", ") + (v ? v->name : "#" + std::to_string(r));
  }
  return list;
}

}  // namespace

int describeCommand(const std::vector<std::string>& argv) {
  Arguments args("describe", argv);
  if (args.help()) {
    std::cout << kHelp;
    return 0;
  }
  const auto path = searchPath(args);
  const std::string kind = args.positionals(1, 1, "component KIND")[0];
  const host::PluginRegistry plugins = loadPlugins(path);
  const auto component = plugins.createComponent(kind);
  const ComponentInfo& info = component->info();
  const host::Plugin* plugin = plugins.pluginForKind(kind);
  std::cout << info.kind << ": " << info.description << "\n"
            << "plugin " << plugin->name() << " " << plugin->version() << ", " << plugin->file().string() << "\n"
            << "variable step size: " << (info.canHandleVariableStepSize ? "yes" : "no")
            << ", save/restore state: " << (info.canGetAndSetState ? "yes" : "no") << "\n\nvariables:\n";
  std::vector<std::vector<std::string>> rows = {
      {"ref", "name", "causality", "variability", "unit", "start", "description", "depends on"}};
  for (const auto& v : info.variables) {
    std::ostringstream start;
    start.precision(10);
    start << v.start;
    rows.push_back({std::to_string(v.valueRef), v.name, toString(v.causality), toString(v.variability), v.unit,
                    start.str(), v.description, v.causality == Causality::output ? names(info, v.dependsOn) : ""});
  }
  printTable(rows);
  std::cout << "\nports:\n";
  if (info.ports.empty()) std::cout << "  (none)\n";
  rows = {{"name", "causality", "width", "elements"}};
  for (const auto& p : info.ports)
    rows.push_back({p.name, toString(p.causality), std::to_string(p.elements.size()), names(info, p.elements)});
  if (!info.ports.empty()) printTable(rows);
  return 0;
}

}  // namespace mechsim::cli
