// Round trip: every component kind of a shipped scenario is exported as an FMU (FMI 3.0 or 2.0) by
// `mechsim export-fmu`, and the scenario is run again with every component replaced by its FMU
// (`kind: fmu`, fmu_scenario.hpp); the CSV must be bit-identical to the native run's. And every
// in-tree kind, in a scenario or not, imports again with its variables and steps as the native one.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <tuple>
#include <vector>

#include "fmi_import_support.hpp"
#include "mechsim/fmi/import/imported_fmu.hpp"
#include "fmu_scenario.hpp"
#include "mechsim/test/horizon.hpp"

namespace mechsim::fmi::test {
namespace {

std::string fmuFile(const std::string& kind, int version) { return "fmus/" + kind + "_fmi" + std::to_string(version) + ".fmu"; }

std::string readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The first line in which two CSV texts differ, for the failure message.
std::string firstDifference(const std::string& a, const std::string& b) {
  std::istringstream x(a), y(b);
  std::string lx, ly;
  for (int line = 1;; ++line) {
    const bool more = static_cast<bool>(std::getline(x, lx)) | static_cast<bool>(std::getline(y, ly));
    if (!more) break;
    if (lx != ly) return "line " + std::to_string(line) + ":\n native: " + lx.substr(0, 300) + "\n    fmu: " + ly.substr(0, 300);
    lx.clear();
    ly.clear();
  }
  return "none";
}

class RoundTrip : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(RoundTrip, EveryComponentAsItsFmuGivesABitIdenticalCsv) {
  const auto& [scenarioName, version] = GetParam();
  const fs::path dir = scratchDir();
  const fs::path scenario = fs::path(MECHSIM_SCENARIO_DIR) / (scenarioName + ".yaml");
  // 600 steps: past the humanoid's support exchange at 0.5 s (20 steps under the sanitizers).
  const std::string stop = mechsim::test::kSanitizedBuild ? "0.02" : "0.6";
  const host::Scenario s = host::loadScenario(scenario);

  fs::create_directories(dir / "fmus");
  std::set<std::string> kinds;
  for (const auto& c : s.components) kinds.insert(c.kind);
  for (const auto& kind : kinds) {
    const CommandResult r = runMechsim("export-fmu " + kind + " --fmi-version " + std::to_string(version) + " -o '" +
                                       (dir / fmuFile(kind, version)).string() + "'");
    ASSERT_EQ(r.exitCode, 0) << kind << ": " << r.output;
  }
  const fs::path fmuScenarioFile = writeText(dir / (scenarioName + "_fmu.yaml"),
                                               withFmus(s, plugins(), [&](const host::ComponentSpec& c) { return fmuFile(c.kind, version); }));

  const CommandResult native = runMechsim("run '" + scenario.string() + "' --stop " + stop + " -o '" +
                                          (dir / "native.csv").string() + "'");
  ASSERT_EQ(native.exitCode, 0) << native.output;
  const CommandResult fmu = runMechsim("run '" + fmuScenarioFile.string() + "' --stop " + stop + " -o '" +
                                       (dir / "fmu.csv").string() + "'");
  ASSERT_EQ(fmu.exitCode, 0) << fmu.output;
  EXPECT_NE(fmu.output.find(std::to_string(s.components.size()) + " components"), std::string::npos) << fmu.output;

  const std::string a = readAll(dir / "native.csv"), b = readAll(dir / "fmu.csv");
  const std::size_t rows = static_cast<std::size_t>(std::count(a.begin(), a.end(), '\n'));
  EXPECT_EQ(rows, 2 + static_cast<std::size_t>(std::llround(std::stod(stop) / s.experiment.step)));  // header, t0
  EXPECT_TRUE(a == b) << "first difference: " << firstDifference(a, b);
}

// Name -> (type, causality) of the parameters, inputs and outputs.
std::map<std::string, std::pair<VariableType, Causality>> interfaceOf(const Component& c) {
  std::map<std::string, std::pair<VariableType, Causality>> vars;
  for (const auto& v : c.info().variables)
    if (v.causality != Causality::local) vars[v.name] = {v.type, v.causality};
  return vars;
}

// Float64 outputs after initialization and one 1 ms step from the start values (the status if a
// call fails: a kind that needs inputs fails the same way as its FMU).
std::string firstStep(Component& c) {
  std::ostringstream os;
  os.precision(17);
  Status s = c.enterInitialization(1e-8, 0.0, 1.0);
  if (succeeded(s)) s = c.exitInitialization();
  if (succeeded(s)) s = c.doStep(0.0, 1e-3);
  if (!succeeded(s)) return std::string("failed: ") + toString(s);
  for (const auto& v : c.info().variables) {
    if (v.causality != Causality::output || v.type != VariableType::float64) continue;
    double x = 0.0;
    if (!succeeded(c.getReal(&v.valueRef, 1, &x))) return "getReal(" + v.name + ") failed";
    os << v.name << '=' << x << ' ';
  }
  return os.str();
}

TEST(RoundTripEveryKind, ImportsWithTheNativeVariablesAndStepsAsTheNativeKind) {
  const fs::path dir = scratchDir();
  ASSERT_FALSE(plugins().kindNames().empty());
  // Both versions in the Release build; FMI 3.0 under the sanitizers, where an export takes seconds.
  const std::vector<int> versions = mechsim::test::kSanitizedBuild ? std::vector<int>{3} : std::vector<int>{3, 2};
  for (const std::string& kind : plugins().kindNames())
    for (int version : versions) {
      const fs::path file = dir / (kind + "_fmi" + std::to_string(version) + ".fmu");
      const CommandResult r =
          runMechsim("export-fmu " + kind + " --fmi-version " + std::to_string(version) + " -o '" + file.string() + "'");
      ASSERT_EQ(r.exitCode, 0) << kind << ": " << r.output;
      const fmi::ImportedFmu fmu = fmi::importFmu(file, "x");
      const std::shared_ptr<Component> native = plugins().createComponent(kind);
      EXPECT_EQ(interfaceOf(*fmu.component), interfaceOf(*native)) << kind << " FMI " << version;
      EXPECT_EQ(firstStep(*fmu.component), firstStep(*native)) << kind << " FMI " << version;
      fmu.component->terminate();
      native->terminate();
    }
}

INSTANTIATE_TEST_SUITE_P(Fmi, RoundTrip,
                         ::testing::Combine(::testing::Values("rus6_tracking", "rrrur3_trocar", "humanoid_walk"),
                                            ::testing::Values(3, 2)),
                         [](const ::testing::TestParamInfo<std::tuple<std::string, int>>& p) {
                           return std::get<0>(p.param) + "_fmi" + std::to_string(std::get<1>(p.param));
                         });

}  // namespace
}  // namespace mechsim::fmi::test
