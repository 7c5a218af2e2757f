// The conformance kit's FMU checks (conformance/, `mechsim conformance X.fmu`): good FMUs
// pass every check; each broken FMU is failed by exactly the check meant for its defect (the others
// pass, or are skipped because that check is their prerequisite). The broken FMUs are faulty builds
// of the hand-written FMU (lag_gain/lag_gain_faults.h) or the hand-written FMU edited here.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "fmi_import_support.hpp"
#include "mechsim/conformance/fmu_runner.hpp"
#include "mechsim/fmi/function_names.hpp"

namespace mechsim::fmi::test {
namespace {

using conformance::Report;
using conformance::Verdict;

Report check(const fs::path& fmu) { return conformance::runFmu(fmu.string()); }

std::set<std::string> checksWith(const Report& r, Verdict v) {
  std::set<std::string> names;
  for (const auto& c : r.results)
    if (c.finding.verdict == v) names.insert(c.check);
  return names;
}

std::string summary(const Report& r) {
  std::string text;
  for (const auto& c : r.results)
    text += std::string(conformance::toString(c.finding.verdict)) + "  " + c.check + ": " + c.finding.message + "\n";
  return text;
}

// Every check ran and passed (step_size may be skipped for an FMU without variable steps).
void expectAllPassed(const Report& r, bool variableStep) {
  EXPECT_EQ(r.results.size(), conformance::fmuCheckNames().size());
  EXPECT_EQ(checksWith(r, Verdict::failed), std::set<std::string>{}) << summary(r);
  EXPECT_EQ(checksWith(r, Verdict::skipped),
            variableStep ? std::set<std::string>{} : std::set<std::string>{"component.step_size"})
      << summary(r);
}

// The Finding of check `name` in `r`.
conformance::Finding findingOf(const Report& r, const std::string& name) {
  for (const auto& c : r.results)
    if (c.check == name) return c.finding;
  ADD_FAILURE() << "no check " << name;
  return {};
}

TEST(FmiConformance, HandWrittenFmusPassEveryCheck) {
  for (int version : {3, 2}) {
    SCOPED_TRACE("FMI " + std::to_string(version));
    const Report r = check(lagGainFmu(version));
    expectAllPassed(r, true);
    // Save/restore is exercised (lag_gain can get, set and serialize its state), the token refused.
    EXPECT_NE(findingOf(r, "component.determinism").message.find("save, step, restore"), std::string::npos) << summary(r);
    EXPECT_NE(findingOf(r, "fmu.functions").message.find("all " + std::to_string(requiredFunctions(version).size())),
              std::string::npos)
        << summary(r);
  }
}

TEST(FmiConformance, ExportedFmusPassEveryCheck) {
  const fs::path dir = scratchDir();
  for (const auto& [kind, version] : std::vector<std::pair<std::string, int>>{{"rus6.plant", 3}, {"controller.pd2", 2}}) {
    SCOPED_TRACE(kind + " FMI " + std::to_string(version));
    const fs::path fmu = dir / (kind + std::to_string(version) + ".fmu");
    const auto e = runMechsim("export-fmu " + kind + " -o '" + fmu.string() + "' --fmi-version " + std::to_string(version));
    ASSERT_EQ(e.exitCode, 0) << e.output;
    const Report r = check(fmu);
    expectAllPassed(r, fmi::inspectFmu(fmu).description.canHandleVariableStepSize);
    if (kind == "controller.pd2") {  // feedthrough: the controller's outputs depend on its inputs at once
      EXPECT_NE(findingOf(r, "component.feedthrough").message.find("none moved"), std::string::npos) << summary(r);
    }
  }
}

// The hand-written FMI 3.0 FMU with modelDescription.xml edited.
class FmiConformanceBroken : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scratchDir();
    entries_ = entriesOf(lagGainFmu(3));
    xml_ = entries_.at("modelDescription.xml");
  }
  fs::path withXml(const std::string& from, const std::string& to) {
    auto entries = entries_;
    entries["modelDescription.xml"] = replaced(xml_, from, to);
    return writeZip(dir_ / "broken.fmu", entries);
  }
  // Exactly `name` fails, with a message containing `reason`.
  void expectOnlyFailure(const fs::path& fmu, const std::string& name, const std::string& reason) {
    const Report r = check(fmu);
    EXPECT_EQ(checksWith(r, Verdict::failed), std::set<std::string>{name}) << summary(r);
    EXPECT_NE(findingOf(r, name).message.find(reason), std::string::npos)
        << "expected: " << reason << "\n" << summary(r);
  }

  fs::path dir_;
  std::map<std::string, std::string> entries_;
  std::string xml_;
};

TEST_F(FmiConformanceBroken, ArchiveEntryCompressedWithBzip2) {
  if (!zip_compression_method_supported(ZIP_CM_BZIP2, 1)) GTEST_SKIP() << "this libzip cannot write bzip2";
  const fs::path fmu = dir_ / "bzip2.fmu";
  int code = 0;
  zip_t* z = zip_open(fmu.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
  ASSERT_NE(z, nullptr);
  for (const auto& [name, data] : entries_) {
    const zip_int64_t i = zip_file_add(z, name.c_str(), zip_source_buffer(z, data.data(), data.size(), 0), 0);
    ASSERT_GE(i, 0) << name;
    if (name == "modelDescription.xml") {
      ASSERT_EQ(zip_set_file_compression(z, static_cast<zip_uint64_t>(i), ZIP_CM_BZIP2, 0), 0);
    }
  }
  ASSERT_EQ(zip_close(z), 0);
  // libzip reads bzip2, so the importer and every other check still work: only the layout check fails.
  expectOnlyFailure(fmu, "fmu.archive", "entry 'modelDescription.xml' is compressed with bzip2");
}

TEST_F(FmiConformanceBroken, ArchiveBinaryInTheFmi2PlatformFolder) {
  auto entries = entries_;
  entries["binaries/linux64/lag_gain.so"] = entries.at("binaries/x86_64-linux/lag_gain.so");
  entries.erase("binaries/x86_64-linux/lag_gain.so");
  expectOnlyFailure(writeZip(dir_ / "platform.fmu", entries), "fmu.archive",
                    "no binaries/x86_64-linux/lag_gain.so (FMI 3.0's folder for x86_64 Linux); the binary is at "
                    "binaries/linux64/lag_gain.so, the folder of FMI 2.0");
}

TEST_F(FmiConformanceBroken, XmlWithoutInstantiationToken) {
  expectOnlyFailure(withXml("instantiationToken=\"{a5e0c1d2-lag-gain-fmi3}\"", ""), "fmu.xml",
                    "the required attribute 'instantiationToken' is missing");
}

TEST_F(FmiConformanceBroken, VariablesParameterThatIsContinuous) {
  expectOnlyFailure(withXml("causality=\"parameter\" variability=\"fixed\" start=\"0.1\"",
                            "causality=\"parameter\" variability=\"continuous\" start=\"0.1\""),
                    "fmu.variables", "<Float64 name=\"T\">: causality 'parameter' with variability 'continuous' is not a combination");
}

TEST_F(FmiConformanceBroken, ValueReferenceUsedTwice) {
  // time (ignored by the importer) takes the value reference of the Int32 steps.
  expectOnlyFailure(withXml("name=\"time\" valueReference=\"0\"", "name=\"time\" valueReference=\"8\""),
                    "fmu.value_references", "valueReference 8 is used by 'time' (Float64, line");
}

TEST_F(FmiConformanceBroken, UnitNotDefined) {
  expectOnlyFailure(withXml("start=\"0.1\" unit=\"s\"", "start=\"0.1\" unit=\"sec\""), "fmu.units",
                    "<Float64 name=\"T\">: unit 'sec' is not defined in <UnitDefinitions>");
}

TEST_F(FmiConformanceBroken, ModelStructureMissesAnOutput) {
  // The importer takes g as depending on every input, as before: only the structure check sees it.
  expectOnlyFailure(withXml("<Output valueReference=\"7\"/>", ""), "fmu.model_structure",
                    "output 'g' is not listed in <ModelStructure> as an <Output>");
}

TEST_F(FmiConformanceBroken, DependenciesHideAFeedthrough) {
  // g = k v, declared as depending on u only: the exchange plan would read g before setting v.
  expectOnlyFailure(withXml("<Output valueReference=\"7\"/>", "<Output valueReference=\"7\" dependencies=\"3\"/>"),
                    "component.feedthrough", "output 'g' changed from 0 to 0.002 when only input 'v' was set");
}

struct FaultCase {
  std::string fault;   // LAG_GAIN_FAULT_<FAULT> in lowercase
  std::string check;   // the one check that fails
  std::string reason;  // part of its message
};

void PrintTo(const FaultCase& f, std::ostream* os) { *os << f.fault; }

class FmiConformanceFaulty : public ::testing::TestWithParam<FaultCase> {};

TEST_P(FmiConformanceFaulty, FailsExactlyItsCheck) {
  const FaultCase& f = GetParam();
  const Report r = check(fs::path(MECHSIM_FAULTY_FMU_DIR) / ("lag_gain3_" + f.fault + ".fmu"));
  EXPECT_EQ(checksWith(r, Verdict::failed), std::set<std::string>{f.check}) << summary(r);
  EXPECT_NE(findingOf(r, f.check).message.find(f.reason), std::string::npos) << "expected: " << f.reason << "\n" << summary(r);
}

INSTANTIATE_TEST_SUITE_P(
    Faults, FmiConformanceFaulty,
    ::testing::Values(
        FaultCase{"missing_function", "fmu.functions",
                  "does not export 1 of the " + std::to_string(requiredFunctions(3).size()) +
                      " FMI 3.0 functions the standard requires: fmi3GetAdjointDerivative"},
        FaultCase{"any_token", "fmu.token", "the binary instantiated with the wrong instantiationToken"},
        FaultCase{"terminate_anytime", "fmu.lifecycle", "Terminate in Instantiated returned ok instead of an error"},
        FaultCase{"accept_nan", "fmu.invalid_values", "Set of 'T' = nan in Instantiated returned ok instead of an error"},
        FaultCase{"lossy_state", "component.determinism", "after restoreState: doStep(0.0100"},
        FaultCase{"fixed_step", "component.step_size", "declares canHandleVariableStepSize but doStep"},
        // At rest with the start values (u = y = 0): only the moved inputs show it.
        FaultCase{"fixed_internal_step", "component.step_honoured",
                  "with every input moved: doStep(0, 0.002) ends bit for bit where doStep(0, 0.001) does"},
        FaultCase{"stateful_get", "component.getters", "changed the results of the steps that followed"},
        FaultCase{"late_unsaved_state", "component.long_horizon",
                  "the state saved at t = 0.05 s and stepping again differs from the first time"}),
    [](const ::testing::TestParamInfo<FaultCase>& info) { return info.param.fault; });

TEST(FmiConformanceCli, ChecksAnFmuWithJUnitOutput) {
  const fs::path dir = scratchDir();
  const fs::path junit = dir / "lag.xml";
  const auto good = runMechsim("conformance '" + std::string(MECHSIM_LAG_GAIN_FMU2) + "' --junit '" + junit.string() + "'");
  EXPECT_EQ(good.exitCode, 0) << good.output;
  EXPECT_NE(good.output.find("PASS  fmu.model_structure"), std::string::npos) << good.output;
  EXPECT_NE(good.output.find("summary: 20 passed, 0 failed, 0 skipped"), std::string::npos) << good.output;
  std::ifstream in(junit);
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(xml.find("name=\"fmu.token\""), std::string::npos) << xml;

  // The stand-alone program, on a faulty FMU: exit code 1 and the failing check named.
  const auto bad = runCommand("'" + std::string(MECHSIM_CONFORMANCE_RUNNER) + "' '" + MECHSIM_FAULTY_FMU_DIR +
                              "/lag_gain3_any_token.fmu'");
  EXPECT_EQ(bad.exitCode, 1) << bad.output;
  EXPECT_NE(bad.output.find("FAIL  fmu.token"), std::string::npos) << bad.output;

  const auto usage = runMechsim("conformance '" + std::string(MECHSIM_LAG_GAIN_FMU3) + "' --kind lag_gain");
  EXPECT_EQ(usage.exitCode, 2) << usage.output;
  EXPECT_NE(usage.output.find("--kind and --no-mechanism apply to plugins, not to the FMU"), std::string::npos)
      << usage.output;
}

}  // namespace
}  // namespace mechsim::fmi::test
