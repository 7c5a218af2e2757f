// Each broken fixture must be rejected by exactly the check meant to catch it (every other check
// passes or is skipped because that one failed); the correct fixture must pass every check.
#include <gtest/gtest.h>

#include "fixture_paths.hpp"
#include "mechsim/conformance/runner.hpp"

namespace mechsim::conformance {
namespace {

std::string failures(const Report& r) {
  std::string s;
  for (const auto& c : r.results)
    if (c.finding.verdict == Verdict::failed) s += "\n  " + c.check + " [" + c.subject + "]: " + c.finding.message;
  return s.empty() ? " none" : s;
}

TEST(ConformanceKit, CorrectFixturePassesEveryCheck) {
  const Report r = runPlugin(fixturePlugin("correct"));
  EXPECT_EQ(r.count(Verdict::failed), 0) << failures(r);
  EXPECT_EQ(r.count(Verdict::skipped), 0);
  // plugin.descriptor + 13 component checks × 3 kinds + 8 mechanism checks.
  EXPECT_EQ(r.results.size(), 1u + 13u * 3u + 8u);
}

// A NaN output with a warning naming it is what a documented singular output does: no defect.
TEST(ConformanceKit, AnnouncedNanOutputPassesEveryCheck) {
  const Report r = runPlugin(fixturePlugin("announced_nan_output"));
  EXPECT_EQ(r.count(Verdict::failed), 0) << failures(r);
  EXPECT_EQ(r.count(Verdict::skipped), 0);
}

struct Defect {
  const char* fixture;
  const char* check;
  const char* subject;
};

class BrokenFixture : public ::testing::TestWithParam<Defect> {};

TEST_P(BrokenFixture, IsRejectedByExactlyItsCheck) {
  const Defect d = GetParam();
  const Report r = runPlugin(fixturePlugin(d.fixture));
  ASSERT_EQ(r.count(Verdict::failed), 1) << "failures:" << failures(r);
  for (const auto& c : r.results)
    if (c.finding.verdict == Verdict::failed) {
      EXPECT_EQ(c.check, d.check) << c.finding.message;
      EXPECT_EQ(c.subject, d.subject);
      EXPECT_FALSE(c.finding.message.empty());
    }
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, BrokenFixture,
    ::testing::Values(Defect{"duplicate_value_ref", "component.metadata", "slider_crank.plant"},
                      Defect{"crash_lifecycle", "component.lifecycle", "slider_crank.plant"},
                      Defect{"hidden_global_state", "component.independence", "slider_crank.plant"},
                      Defect{"wrong_ik_velocity", "ik.velocity", "mechanism"},
                      Defect{"inconsistent_inverse_dynamics", "dynamics.inverse_forward", "mechanism"},
                      Defect{"wrong_abi", "plugin.descriptor", "plugin"},
                      Defect{"silent_nan_output", "component.run", "slider_crank.plant"},
                      Defect{"undeclared_feedthrough", "component.feedthrough", "slider_crank.ik"},
                      Defect{"fixed_internal_step", "component.step_honoured", "slider_crank.plant"},
                      Defect{"late_unsaved_state", "component.long_horizon", "slider_crank.plant"},
                      Defect{"stateful_getter", "component.getters", "slider_crank.plant"}),
    [](const ::testing::TestParamInfo<Defect>& info) { return std::string(info.param.fixture); });

TEST(ConformanceKit, CrashIsReportedWithTheSignalAndTheCall) {
  RunOptions options;
  options.kinds = {"slider_crank.plant"};
  options.mechanism = false;
  const Report r = runPlugin(fixturePlugin("crash_lifecycle"), options);
  for (const auto& c : r.results)
    if (c.check == "component.lifecycle") {
      EXPECT_EQ(c.finding.verdict, Verdict::failed);
      // A segfault, or with UBSan an abort report; both name the call that was running.
      EXPECT_NE(c.finding.message.find("doStep(0, h) on a fresh instance"), std::string::npos) << c.finding.message;
    }
}

TEST(ConformanceKit, PrerequisiteFailureSkipsDependentChecks) {
  RunOptions options;
  options.kinds = {"slider_crank.plant"};
  options.mechanism = false;
  const Report r = runPlugin(fixturePlugin("hidden_global_state"), options);
  bool sawThreads = false;
  for (const auto& c : r.results)
    if (c.check == "component.threads") {
      sawThreads = true;
      EXPECT_EQ(c.finding.verdict, Verdict::skipped);
      EXPECT_NE(c.finding.message.find("component.independence"), std::string::npos);
    }
  EXPECT_TRUE(sawThreads);
}

}  // namespace
}  // namespace mechsim::conformance
