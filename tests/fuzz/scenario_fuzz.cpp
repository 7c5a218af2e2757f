// Fuzz target: scenario text through the scenario reader. Every input either parses or is refused
// with a HostError; any other exception, a crash or a sanitizer report is a defect.
#include <cstddef>
#include <cstdint>
#include <string>

#include "mechsim/host/error.hpp"
#include "mechsim/host/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    mechsim::host::Scenario scenario = mechsim::host::parseScenario(text, "fuzz.yaml");
    // What the CLI does next with a parsed scenario, short of loading plugins: a shorter stop and
    // an override, both of which re-check the experiment.
    mechsim::host::applyStop(scenario, "0.5");
    if (!scenario.components.empty())
      mechsim::host::applyOverride(scenario, scenario.components.front().name + ".gain_deg=45");
  } catch (const mechsim::host::HostError&) {
  }
  return 0;
}
