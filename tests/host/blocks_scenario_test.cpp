// The blocks demo scenario with the real blocks plugin: it runs, the PD law holds in every row, the
// trajectory ends at its end pose, and 1 and 2 threads agree bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "host_test_support.hpp"
#include "mechsim/host/diagram.hpp"
#include "mechsim/host/master.hpp"
#include "mechsim/host/scenario.hpp"

namespace mechsim::host::test {
namespace {

const fs::path kDemo = fs::path(MECHSIM_SOURCE_DIR) / "scenarios" / "blocks_demo.yaml";

MemorySink runDemo(unsigned threads) {
  static const PluginRegistry plugins({fs::path(MECHSIM_BUILD_PLUGIN_DIR)});
  Diagram d = Diagram::build(loadScenario(kDemo), plugins);
  MemorySink sink;
  runDiagram(d, sink, onThreads(threads));
  return sink;
}

TEST(BlocksDemo, PdLawAndEndPoseHold) {
  const MemorySink s = runDemo(2);
  ASSERT_EQ(s.rows.size(), 1001u);  // 10 s at 0.01 s, plus t = 0
  const char* channels[] = {"x", "y", "z", "alpha", "beta", "gamma"};
  const char* units[] = {"m", "m", "m", "rad", "rad", "rad"};
  // The scenario file: kp = 100, kd = 20, measured pose (0, 0, 0.5, 0, 0, 0), measured rate 0.
  const double measured[] = {0, 0, 0.5, 0, 0, 0};
  constexpr double kPi = 3.14159265358979323846;
  const double endPose[] = {0.10, 0.05, 0.55, 20 * kPi / 180, 10 * kPi / 180, -15 * kPi / 180};
  for (int c = 0; c < 6; ++c) {
    const std::string ch = channels[c], unit = units[c];
    const std::size_t x = s.column("traj.position." + ch + " [" + unit + "]");
    const std::size_t v = s.column("traj.velocity." + ch + " [" + unit + "/s]");
    const std::size_t a = s.column("traj.acceleration." + ch + " [" + unit + "/s2]");
    const std::size_t cmd = s.column("pd.a_cmd[" + std::to_string(c + 1) + "] [1/s2]");
    for (const auto& row : s.rows) {
      const double expected = row[a] + 20.0 * row[v] + 100.0 * (row[x] - measured[c]);
      // 1e-12: the same three-term sum in another order; terms are below 100 in magnitude.
      EXPECT_NEAR(row[cmd], expected, 1e-12) << ch;
    }
    // The quintic reaches its end pose with zero rate at start_time + duration = 10 s (s(1) = 1,
    // s'(1) = 0); 1e-12 covers the round-off of evaluating the polynomial at 1.
    EXPECT_NEAR(s.rows.back()[x], endPose[c], 1e-12) << ch;
    EXPECT_NEAR(s.rows.back()[v], 0.0, 1e-12) << ch;
  }
}

TEST(BlocksDemo, OneAndTwoThreadsAgreeBitForBit) {
  const MemorySink one = runDemo(1), two = runDemo(2);
  ASSERT_EQ(one.rows.size(), two.rows.size());
  for (std::size_t k = 0; k < one.rows.size(); ++k)
    ASSERT_EQ(std::memcmp(one.rows[k].data(), two.rows[k].data(), one.rows[k].size() * sizeof(double)), 0) << k;
}

}  // namespace
}  // namespace mechsim::host::test
