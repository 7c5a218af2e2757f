#include "mechsim/conformance/cli.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>

#include "mechsim/conformance/junit.hpp"
#include "mechsim/conformance/runner.hpp"
#include "mechsim/host/plugin_loader.hpp"

namespace mechsim::conformance {

namespace {

void usage(std::ostream& out, const FmuRunner& fmu) {
  out << "usage: mechsim conformance PLUGIN|FILE.fmu [--kind KIND]... [--no-mechanism] [--junit FILE]\n"
         "                           [--no-fork] [--timeout SECONDS]\n"
         "\n"
         "Checks a plugin against the mechsim contracts, or an FMU against the FMI standard and the\n"
         "component contract, one line per check.\n"
         "  PLUGIN           a plugin file, or the name of a plugin on the search path\n"
         "                   (MECHSIM_PLUGIN_PATH, then the build's plugin folder)\n"
         "  FILE.fmu         an FMI 3.0 or 2.0 Co-Simulation FMU\n"
         "  --kind KIND      check only this component kind (repeatable); implies --no-mechanism\n"
         "  --no-mechanism   skip the mechanism checks\n"
         "  --junit FILE     also write the results as JUnit XML\n"
         "  --no-fork        run checks in this process (a crash then ends the run)\n"
         "  --timeout S      fail a check still running after S seconds (default 120)\n"
         "Exit status: 0 all checks passed or were skipped, 1 a check failed, 2 usage or plugin not found.\n"
         "\nChecks:";
  for (const auto& name : checkNames()) out << ' ' << name;
  out << '\n';
  if (fmu.run) {
    out << "FMU checks:";
    for (const auto& name : fmu.checks) out << ' ' << name;
    out << '\n';
  }
}

bool isFmuFile(const std::string& name) {
  return name.size() > 4 && name.compare(name.size() - 4, 4, ".fmu") == 0;
}

// A file path as given, or the file of the plugin named `name` on the search path ("" if none).
std::string resolvePlugin(const std::string& name) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(name, ec)) return name;
  const host::PluginRegistry registry(host::PluginRegistry::defaultSearchPath());
  if (const host::Plugin* p = registry.findPlugin(name)) return p->file().string();
  return {};
}

}  // namespace

int runCli(const std::vector<std::string>& args, std::ostream& out, const FmuRunner& fmu) {
  RunOptions options;
  std::string plugin, junit;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* option) -> const std::string* {
      if (i + 1 < args.size()) return &args[++i];
      out << "mechsim conformance: " << option << " needs a value\n";
      return nullptr;
    };
    if (a == "--help" || a == "-h") {
      usage(out, fmu);
      return 0;
    } else if (a == "--kind") {
      const std::string* v = value("--kind");
      if (!v) return 2;
      options.kinds.push_back(*v);
      options.mechanism = false;
    } else if (a == "--no-mechanism") {
      options.mechanism = false;
    } else if (a == "--junit") {
      const std::string* v = value("--junit");
      if (!v) return 2;
      junit = *v;
    } else if (a == "--no-fork") {
      options.isolation.fork = false;
    } else if (a == "--timeout") {
      const std::string* v = value("--timeout");
      if (!v) return 2;
      try {
        options.isolation.timeoutSeconds = static_cast<unsigned>(std::stoul(*v));
      } catch (const std::exception&) {
        out << "mechsim conformance: --timeout needs a whole number of seconds, got '" << *v << "'\n";
        return 2;
      }
    } else if (!a.empty() && a[0] == '-') {
      out << "mechsim conformance: unknown option '" << a << "' (see --help)\n";
      return 2;
    } else if (plugin.empty()) {
      plugin = a;
    } else {
      out << "mechsim conformance: one plugin at a time ('" << plugin << "' and '" << a << "')\n";
      return 2;
    }
  }
  if (plugin.empty()) {
    usage(out, fmu);
    return 2;
  }
  const bool isFmu = isFmuFile(plugin);
  if (isFmu && !fmu.run) {
    out << "mechsim conformance: '" << plugin << "' is an FMU, but this program has no FMU checks\n";
    return 2;
  }
  if (isFmu && (!options.kinds.empty() || !options.mechanism)) {
    out << "mechsim conformance: --kind and --no-mechanism apply to plugins, not to the FMU '" << plugin << "'\n";
    return 2;
  }
  std::error_code ec;
  if (isFmu && !std::filesystem::is_regular_file(plugin, ec)) {
    out << "mechsim conformance: no FMU file '" << plugin << "'\n";
    return 2;
  }
  const std::string file = isFmu ? plugin : resolvePlugin(plugin);
  if (file.empty()) {
    out << "mechsim conformance: '" << plugin << "' is neither a file nor a plugin on the search path\n";
    return 2;
  }

  out << "mechsim conformance: " << file << "\n";
  const ResultSink print = [&out](const CheckResult& r) {
    out << toString(r.finding.verdict) << "  " << std::left << std::setw(26) << r.check << " [" << r.subject << "]  "
        << r.finding.message << "\n";
    out.flush();
  };
  const Report report = isFmu ? fmu.run(file, options, print) : runPlugin(file, options, print);
  for (const auto& kind : options.kinds) {
    bool found = false;
    for (const auto& r : report.results) found = found || r.subject == kind;
    if (!found && report.allPassed()) {
      out << "mechsim conformance: the plugin has no component kind '" << kind << "'\n";
      return 2;
    }
  }
  out << "summary: " << report.count(Verdict::passed) << " passed, " << report.count(Verdict::failed) << " failed, "
      << report.count(Verdict::skipped) << " skipped\n";
  if (!junit.empty()) {
    std::ofstream xml(junit);
    writeJUnit({report}, xml);
    if (!xml) {
      out << "mechsim conformance: cannot write '" << junit << "'\n";
      return 2;
    }
  }
  return report.allPassed() ? 0 : 1;
}

}  // namespace mechsim::conformance
