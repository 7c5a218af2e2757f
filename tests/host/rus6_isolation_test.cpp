// scenarios/rus6_tracking.yaml with the real plugins, for its first 0.2 s: every component in a
// worker process of its own (`mechsim run --isolate`) gives the same CSV, byte for byte, as the
// run in the host's process.
#include <gtest/gtest.h>

#include "host_test_support.hpp"

namespace mechsim::host::test {
namespace {

TEST(Isolation, Rus6TrackingIsBitIdenticalInWorkerProcesses) {
  const fs::path dir = scratchDir();
  const std::string run = "run '" + (fs::path(MECHSIM_SOURCE_DIR) / "scenarios" / "rus6_tracking.yaml").string() +
                          "' --stop 0.2 --quiet -o '";
  const CommandResult local = runMechsim(run + (dir / "in.csv").string() + "'");
  ASSERT_EQ(local.exitCode, 0) << local.output;
  const CommandResult isolated = runMechsim(run + (dir / "isolated.csv").string() + "' --isolate");
  ASSERT_EQ(isolated.exitCode, 0) << isolated.output;
  const std::vector<std::string> rows = readLines(dir / "in.csv");
  ASSERT_EQ(rows.size(), 202u);  // header, t = 0 ... 0.2 s in steps of 1 ms
  EXPECT_EQ(readLines(dir / "isolated.csv"), rows);
}

}  // namespace
}  // namespace mechsim::host::test
