// The rrrur3 scenarios run end to end through the host (plugins loaded from the build's plugin
// folder) and meet the required bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "mechsim/host/diagram.hpp"
#include "mechsim/host/error.hpp"
#include "mechsim/host/master.hpp"
#include "mechsim/host/plugin_loader.hpp"
#include "mechsim/host/scenario.hpp"
#include "mechsim/test/horizon.hpp"

namespace {

namespace fs = std::filesystem;

class Rows final : public mechsim::host::ResultSink {
 public:
  void begin(const std::vector<std::string>& labels) override { labels_ = labels; }
  void row(double, const std::vector<double>& values) override { rows_.push_back(values); }
  // Largest |f(row)| over all rows of the columns whose labels start with `prefix`.
  std::vector<std::size_t> columns(const std::string& prefix) const {
    std::vector<std::size_t> c;
    for (std::size_t i = 0; i < labels_.size(); ++i)
      if (labels_[i].rfind(prefix, 0) == 0) c.push_back(i);
    EXPECT_FALSE(c.empty()) << "no column starting with '" << prefix << "'";
    return c;
  }
  double maxAbs(const std::string& prefix) const {
    double m = 0.0;
    for (const auto& r : rows_)
      for (std::size_t c : columns(prefix)) m = std::max(m, std::abs(r[c]));
    return m;
  }
  const std::vector<std::vector<double>>& rows() const { return rows_; }

 private:
  std::vector<std::string> labels_;
  std::vector<std::vector<double>> rows_;
};

const mechsim::host::PluginRegistry& plugins() {
  static const mechsim::host::PluginRegistry registry({fs::path(MECHSIM_BUILD_PLUGIN_DIR)});
  return registry;
}

mechsim::host::Scenario load(const char* scenario) {
  return mechsim::host::loadScenario(fs::path(MECHSIM_SOURCE_DIR) / "scenarios" / scenario);
}

Rows run(const mechsim::host::Scenario& s) {
  mechsim::host::Diagram d = mechsim::host::Diagram::build(s, plugins());
  Rows rows;
  mechsim::host::runDiagram(d, rows);
  return rows;
}

// Runs a scenario file, its stop time cut to `stop` s under the sanitizers (test/horizon.hpp).
Rows run(const char* scenario, double sanitizedStop) {
  mechsim::host::Scenario s = load(scenario);
  s.experiment.stop = mechsim::test::simulatedHorizon(s.experiment.stop, sanitizedStop);
  return run(s);
}

TEST(Rrrur3Scenarios, TrocarTrackingStaysWithinTheSpecBounds) {
  const Rows r = run("rrrur3_trocar.yaml", 0.5);
  ASSERT_EQ(r.rows().size(), mechsim::test::kSanitizedBuild ? 501u : 5001u);  // 5 s at 1 ms, plus t = 0
  // Bounds: 1e-4 m and 1e-3 rad (measured about 2e-5 m and 2e-4 rad: the 1 ms torque hold).
  EXPECT_LT(r.maxAbs("id.tracking_error.position"), 1e-4);
  EXPECT_LT(r.maxAbs("id.tracking_error.orientation"), 1e-3);
  EXPECT_LT(r.maxAbs("plant.constraint_residual"), 1e-8);  // rrrur3.md V24 order
}

TEST(Rrrur3Scenarios, StaticHoldAgreesWithStatics) {
  const Rows r = run("rrrur3_static_hold.yaml", 0.5);
  ASSERT_EQ(r.rows().size(), mechsim::test::kSanitizedBuild ? 501u : 2001u);
  EXPECT_LT(r.maxAbs("id.tracking_error.position"), 1e-8);  // within 1e-8 m over 2 s
  // PD correction torque − feedforward (= statics) below 1e-6 of the static torque, per actuator.
  const auto tau = r.columns("id.chain"), ff = r.columns("id.feedforward.");
  ASSERT_EQ(tau.size(), 6u);
  ASSERT_EQ(ff.size(), 6u);
  double staticTorque = 0.0;
  for (std::size_t k = 0; k < 6; ++k) staticTorque = std::max(staticTorque, std::abs(r.rows().front()[ff[k]]));
  ASSERT_GT(staticTorque, 0.1);  // the 0.5 N·m load moment is carried by the actuators
  for (const auto& row : r.rows())
    for (std::size_t k = 0; k < 6; ++k) EXPECT_LE(std::abs(row[tau[k]] - row[ff[k]]), 1e-6 * staticTorque);
}

// The model options are Booleans. The set `thesis` is `default` with thesis_z57 and
// platform_cog_at_centre true (rrrur3.md §4.3): the same rows bit for bit as the options set one by
// one; the options change the static torques (E17, E24); a number is refused naming the option, its
// type and the value.
TEST(Rrrur3Scenarios, ModelOptionsAreBooleans) {
  auto hold = [](const std::vector<std::string>& overrides) {
    mechsim::host::Scenario s = load("rrrur3_static_hold.yaml");
    mechsim::host::applyStop(s, "0.01");
    for (const std::string& o : overrides) mechsim::host::applyOverride(s, o);
    return run(s);
  };
  const Rows byDefault = hold({});
  const Rows options = hold({"id.thesis_z57=true", "id.platform_cog_at_centre=true", "plant.thesis_z57=true",
                             "plant.platform_cog_at_centre=true", "id.fe_world_fixed=false"});
  const Rows thesis = hold({"id.parameter_set=thesis", "plant.parameter_set=thesis"});
  ASSERT_EQ(options.rows().size(), 11u);
  EXPECT_EQ(options.rows(), thesis.rows());
  const auto ff = byDefault.columns("id.feedforward.");
  ASSERT_EQ(ff.size(), 6u);
  double change = 0.0;
  for (std::size_t k : ff) change = std::max(change, std::abs(options.rows().front()[k] - byDefault.rows().front()[k]));
  EXPECT_GT(change, 1e-6);  // N.m; the lever and G5 move by millimetres under a 0.04 kg platform and 2 N

  // A value given in the scenario overrides the chosen set even when it equals the default set's:
  // the thesis set with platform_cog_at_centre false is the default set with thesis_z57 true.
  const Rows thesisOffCentre = hold({"id.parameter_set=thesis", "plant.parameter_set=thesis",
                                     "id.platform_cog_at_centre=false", "plant.platform_cog_at_centre=false"});
  const Rows z57Only = hold({"id.thesis_z57=true", "plant.thesis_z57=true"});
  EXPECT_EQ(thesisOffCentre.rows(), z57Only.rows());
  EXPECT_NE(thesisOffCentre.rows(), thesis.rows());

  mechsim::host::Scenario wrong = load("rrrur3_static_hold.yaml");
  mechsim::host::applyOverride(wrong, "id.thesis_z57=1");
  try {
    mechsim::host::Diagram::build(wrong, plugins());
    FAIL() << "thesis_z57 = 1 was accepted";
  } catch (const mechsim::host::HostError& e) {
    EXPECT_NE(std::string(e.what()).find("--set id.thesis_z57=1: component 'id' (kind rrrur3.inverse_dynamics): "
                                         "'thesis_z57' is Boolean, but '1' is neither true nor false"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
