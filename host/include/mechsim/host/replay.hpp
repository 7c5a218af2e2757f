#pragma once
// `mechsim animate` and `mechsim run --animate`: a 3D replay of a run as one self-contained HTML
// page (host/README.md, "Replay"). What it draws is found in the scenario, never listed by the user:
//   - every component of a plugin with a mechanism whose outputs name all of that mechanism's
//     position coordinates (the plants), posed by the mechanism's bodyPoses from the recorded
//     coordinates, its shapes those of the component's parameter set and of the parameters the
//     mechanism accepts;
//   - the desired path of every trajectory block (kind trajectory.*): each output port with
//     elements <port>.x, .y, .z in m (trajectory.quintic's position, trajectory.gait's pelvis, feet);
//   - the ZMP of a drawn component with a zmp port (the humanoid plant), with zmp.defined if recorded.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "mechsim/host/plugin_loader.hpp"
#include "mechsim/host/scenario.hpp"
#include "mechsim/mechanism.hpp"

namespace mechsim::host {

struct ReplayMechanism {
  std::string instance;
  std::shared_ptr<Mechanism> mechanism;
  std::vector<std::string> coordinates;  // results columns "instance.coordinate", positionCoordinates order
  std::vector<std::string> zmp;          // "instance.zmp.x", .y, .z, or empty
  std::string zmpDefined;                // "instance.zmp.defined", or empty
};

struct ReplayPath {
  std::string label;                 // "instance.port"
  std::vector<std::string> columns;  // x, y, z
};

struct ReplaySetup {
  std::vector<ReplayMechanism> mechanisms;
  std::vector<ReplayPath> desiredPaths;
};

// Throws HostError if the scenario has no component to draw.
ReplaySetup replaySetup(const Scenario& scenario, const PluginRegistry& plugins);
// Every results column the page reads: the coordinates and paths, and the ZMP (without zmp.defined).
std::vector<std::string> replayColumns(const ReplaySetup& setup);
// Adds a record entry for every column of replayColumns (and zmp.defined) the scenario's record list
// does not already hold (as a variable, an element of a listed port or of a listed component); a
// scenario that records every output (no record list) is left alone.
void recordForReplay(Scenario& scenario, const ReplaySetup& setup, const PluginRegistry& plugins);

struct ReplayOptions {
  double fps = 60.0;                 // frames per simulated second (the rows are subsampled)
  // Columns shown live beside the view; empty: the first six columns the replay does not draw.
  std::vector<std::string> shown;
};

// The page for the results file `csv`. Throws HostError naming a missing column or a row whose
// coordinates the mechanism refuses (the time and the mechanism's message).
std::string replayPage(const ReplaySetup& setup, const std::filesystem::path& csv, const ReplayOptions& options);
// replayPage written to `html`; throws HostError if it cannot be written.
void writeReplayPage(const ReplaySetup& setup, const std::filesystem::path& csv, const std::filesystem::path& html,
                     const ReplayOptions& options);
// Whether this mechsim was built with the page (npm and three.js found at configure time).
bool replayPageAvailable() noexcept;

}  // namespace mechsim::host
