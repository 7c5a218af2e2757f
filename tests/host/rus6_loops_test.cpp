// scenarios/two_rus6_tracking.yaml with the real plugins, for its first 50 ms: its two identical
// loops give identical columns (each island sees only its own components), and one thread and two
// threads in every step give the same rows bit for bit.
#include <gtest/gtest.h>

#include <cstring>

#include "host_test_support.hpp"
#include "mechsim/host/diagram.hpp"
#include "mechsim/host/master.hpp"
#include "mechsim/host/scenario.hpp"

namespace mechsim::host::test {
namespace {

MemorySink runLoops(unsigned threads) {
  static const PluginRegistry plugins({fs::path(MECHSIM_BUILD_PLUGIN_DIR)});
  Scenario scenario = loadScenario(fs::path(MECHSIM_SOURCE_DIR) / "scenarios" / "two_rus6_tracking.yaml");
  applyStop(scenario, "0.05");
  Diagram d = Diagram::build(scenario, plugins);
  EXPECT_EQ(d.islands().size(), 2u);
  MemorySink sink;
  runDiagram(d, sink, onThreads(threads));
  return sink;
}

TEST(TwoRus6Loops, LoopsAgreeWithEachOtherAndOnOneAndTwoThreads) {
  const MemorySink one = runLoops(1), two = runLoops(2);
  ASSERT_EQ(one.rows.size(), 51u);
  ASSERT_EQ(two.rows.size(), one.rows.size());
  for (std::size_t k = 0; k < one.rows.size(); ++k)
    ASSERT_EQ(std::memcmp(one.rows[k].data(), two.rows[k].data(), one.rows[k].size() * sizeof(double)), 0) << k;
  // The record lists a_* then b_*, the same variables in the same order.
  const auto& labels = one.labels();
  ASSERT_EQ(labels.size() % 2, 0u);
  const std::size_t half = labels.size() / 2;
  for (std::size_t c = 0; c < half; ++c) {
    ASSERT_EQ(labels[c].substr(0, 2), "a_");
    ASSERT_EQ(labels[c + half], "b_" + labels[c].substr(2));
    for (const auto& row : two.rows) ASSERT_EQ(row[c], row[c + half]) << labels[c];
  }
  // The loop does track: 50 ms in, the position error is far below the scenario's 1e-4 m bound.
  EXPECT_LT(two.rows.back()[two.column("a_error.position_error.norm [m]")], 1e-4);
}

}  // namespace
}  // namespace mechsim::host::test
