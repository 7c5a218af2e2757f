// The rrrur3 scenarios run end to end through the host (plugins loaded from the build's plugin
// folder) and meet the required bounds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "mechsim/host/diagram.hpp"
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

// Runs a scenario file, its stop time cut to `stop` s under the sanitizers (test/horizon.hpp).
Rows run(const char* scenario, double sanitizedStop) {
  static const mechsim::host::PluginRegistry plugins({fs::path(MECHSIM_BUILD_PLUGIN_DIR)});
  mechsim::host::Scenario s = mechsim::host::loadScenario(fs::path(MECHSIM_SOURCE_DIR) / "scenarios" / scenario);
  s.experiment.stop = mechsim::test::simulatedHorizon(s.experiment.stop, sanitizedStop);
  mechsim::host::Diagram d = mechsim::host::Diagram::build(s, plugins);
  Rows rows;
  mechsim::host::runDiagram(d, rows);
  return rows;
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

}  // namespace
