#include <iostream>

#include "arguments.hpp"
#include "commands.hpp"
#include "mechsim/host/output_guard.hpp"
#include "mechsim/host/replay.hpp"
#include "mechsim/host/scenario.hpp"
#include "plugin_options.hpp"

namespace mechsim::cli {

namespace {

const char* kHelp =
    "usage: mechsim animate RESULTS.csv --scenario SCENARIO [-o FILE] [--fps F] [--show comp.var]...\n"
    "                       [--set comp.param=value]... [--plugin-path DIR]...\n"
    "\n"
    "Writes a 3D replay of the run in RESULTS.csv as one self-contained HTML page (three.js and the motion\n"
    "inside; it opens from file:// with no network). Every component of SCENARIO that outputs the joint\n"
    "coordinates of a mechanism (the plants) is drawn with that mechanism's shapes, posed by its own\n"
    "forward kinematics; the trajectory blocks' desired paths, the traced platform or pelvis path and a\n"
    "humanoid's ZMP are drawn too. `mechsim run SCENARIO --animate FILE` records what it needs and writes\n"
    "the page after the run.\n"
    "\n"
    "  -o, --output FILE   the page (default: RESULTS with .html)\n"
    "  --scenario FILE     the scenario the results come from (its components and parameter sets)\n"
    "  --fps F             frames per simulated second (default 60); the rows are subsampled\n"
    "  --show comp.var     a column shown live beside the view; repeatable (default: the first six\n"
    "                      columns that are not drawn)\n"
    "  --set c.p=VALUE     as for `mechsim run`: give the parameters the run was given\n"
    "  --plugin-path DIR   search DIR for plugins first; repeatable\n"
    "\n"
    "In the page: drag to orbit, right-drag to pan, wheel to zoom; ?t=2.5 in the address opens it at 2.5 s.\n";

}  // namespace

int animateCommand(const std::vector<std::string>& argv) {
  Arguments args("animate", argv);
  if (args.help()) {
    std::cout << kHelp;
    return 0;
  }
  const auto output = args.option("-o", "--output");
  const auto scenarioFile = args.option("--scenario");
  host::ReplayOptions options;
  if (const auto fps = args.option("--fps")) options.fps = positiveNumber(args, "--fps", *fps);
  options.shown = args.options("--show");
  const auto overrides = args.options("--set");
  const auto path = searchPath(args);
  const std::filesystem::path csv = args.positionals(1, 1, "RESULTS.csv file")[0];
  if (!scenarioFile) args.fail("--scenario SCENARIO is needed: it names the mechanisms to draw");
  const host::PluginRegistry plugins = loadPlugins(path);
  host::Scenario scenario = host::loadScenario(*scenarioFile);
  for (const auto& o : overrides) host::applyOverride(scenario, o);
  const std::filesystem::path html = output ? std::filesystem::path(*output) : std::filesystem::path(csv).replace_extension(".html");
  std::vector<host::InputFile> inputs = host::inputFiles(scenario, plugins);
  inputs.push_back({"the results", csv});
  host::refuseOutputOverInputs("output", html, inputs);
  host::writeReplayPage(host::replaySetup(scenario, plugins), csv, html, options);
  std::cout << html.string() << "\n";
  return 0;
}

}  // namespace mechsim::cli
