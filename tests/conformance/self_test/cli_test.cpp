// The command line: exit codes, one line per check, JUnit XML, usage errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "fixture_paths.hpp"
#include "mechsim/conformance/cli.hpp"

namespace mechsim::conformance {
namespace {

int countLines(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0;
  return n;
}

TEST(ConformanceCli, HelpListsTheChecks) {
  std::ostringstream out;
  EXPECT_EQ(runCli({"--help"}, out), 0);
  EXPECT_NE(out.str().find("dynamics.virtual_power"), std::string::npos);
}

TEST(ConformanceCli, UsageErrorsExitWithTwo) {
  std::ostringstream out;
  EXPECT_EQ(runCli({}, out), 2);
  EXPECT_EQ(runCli({"--bogus"}, out), 2);
  EXPECT_EQ(runCli({"/no/such/plugin.so"}, out), 2);
  EXPECT_EQ(runCli({fixturePlugin("correct"), "--junit"}, out), 2);
}

TEST(ConformanceCli, OneKindWithJUnit) {
  const std::string xml = ::testing::TempDir() + "conformance_cli_test.xml";
  std::ostringstream out;
  EXPECT_EQ(runCli({fixturePlugin("correct"), "--kind", "slider_crank.ik", "--junit", xml}, out), 0) << out.str();
  EXPECT_EQ(countLines(out.str(), "PASS"), 14) << out.str();  // descriptor + 13 component checks
  std::ifstream in(xml);
  std::stringstream content;
  content << in.rdbuf();
  EXPECT_NE(content.str().find("<testcase classname=\"slider_crank.ik\" name=\"component.lifecycle\""), std::string::npos);
  EXPECT_EQ(content.str().find("<failure"), std::string::npos);
  std::remove(xml.c_str());
}

TEST(ConformanceCli, FailureExitsWithOneAndNamesTheReason) {
  std::ostringstream out;
  EXPECT_EQ(runCli({fixturePlugin("wrong_abi")}, out), 1);
  EXPECT_EQ(countLines(out.str(), "FAIL  plugin.descriptor"), 1) << out.str();
  EXPECT_NE(out.str().find("ABI"), std::string::npos) << out.str();
}

}  // namespace
}  // namespace mechsim::conformance
