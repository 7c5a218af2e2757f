// The plain-C importer (fmi_driver.c) runs exported FMUs of both FMI versions from an unzipped copy
// in a temporary folder, with LD_LIBRARY_PATH and the plugin search path unset.
#include <sstream>

#include "fmi_test_support.hpp"
#include "mechsim/host/plugin_loader.hpp"

namespace mechsim::fmi::test {
namespace {

// The driver's environment: nothing that could point it at mechsim or its libraries.
const std::string kClean = "env -u LD_LIBRARY_PATH -u MECHSIM_PLUGIN_PATH -u MECHSIM_PLUGIN_DIR ";

class FmiDriver : public ::testing::TestWithParam<int> {
 protected:
  // Exports `kind` with `extra` options, unzips it and returns the folder and its description.
  fs::path exported(const std::string& kind, const std::string& extra) {
    const fs::path dir = scratchDir();
    const fs::path fmu = dir / "x.fmu";
    const auto r = runMechsim("export-fmu " + kind + " -o '" + fmu.string() + "' --fmi-version " +
                              std::to_string(GetParam()) + " " + extra);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    const fs::path folder = dir / "unzipped";
    unzip(fmu, folder);
    return folder;
  }
  static std::string xml(const fs::path& folder) {
    std::ifstream in(folder / "modelDescription.xml");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::string driver(const std::string& mode, const fs::path& folder, const Description& d) {
    return kClean + "'" MECHSIM_FMI_DRIVER "' " + mode + " " + std::to_string(GetParam()) + " '" + folder.string() +
           "' '" + d.token() + "'";
  }
};

TEST_P(FmiDriver, PdControllerParametersInputsStateAndRefusals) {
  const fs::path folder = exported("controller.pd2", "--set kp=4");
  const Description d(xml(folder));
  const auto r = runCommand(driver("pd", folder, d) + " " + d.vr("kd") + " " + d.vr("x_d[1]") + " " + d.vr("v_d[1]") +
                            " " + d.vr("a_d[1]") + " " + d.vr("x[1]") + " " + d.vr("v[1]") + " " + d.vr("a_cmd[1]") +
                            " " + d.vr("a_cmd[2]") + " " + d.vr("time"));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find("FAILED"), std::string::npos) << r.output;
}

TEST_P(FmiDriver, QuinticClosedFormAndSerializedStateReplay) {
  const fs::path folder = exported("trajectory.quintic", "");
  const Description d(xml(folder));
  const auto r = runCommand(driver("quintic", folder, d) + " " + d.vr("end.x") + " " + d.vr("duration") + " " +
                            d.vr("position.x") + " " + d.vr("time"));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find("FAILED"), std::string::npos) << r.output;
}

// rus6.plant needs SUNDIALS: the FMU must use its own copy and give the native component's values.
TEST_P(FmiDriver, Rus6PlantIsSelfContainedAndMatchesTheNativeComponentBitForBit) {
  const fs::path folder = exported("rus6.plant", "");
  const Description d(xml(folder));
  const std::vector<std::string> outputs = {"platform.x", "platform.z", "platform.psi"};
  std::string refs;
  for (const auto& o : outputs) refs += " " + d.vr(o);
  const int steps = 5;
  const double h = 1e-3;
  const auto r = runCommand(driver("run", folder, d) + " " + std::to_string(steps) + " 0.001" + refs);
  ASSERT_EQ(r.exitCode, 0) << r.output;

  std::istringstream lines(r.output);
  std::vector<std::vector<double>> fmuValues;
  bool sawSundials = false, sawPlugin = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("lib ", 0) == 0) {
      const std::string path = line.substr(4);
      if (path.find("libsundials") != std::string::npos) {
        sawSundials = true;
        EXPECT_EQ(path.rfind(folder.string(), 0), 0u) << "SUNDIALS mapped from outside the FMU: " << path;
      }
      if (path.find("libmechsim_rus6") != std::string::npos) {
        sawPlugin = true;
        EXPECT_EQ(path.rfind(folder.string(), 0), 0u) << "plugin mapped from outside the FMU: " << path;
      }
    } else if (line.rfind("step ", 0) == 0) {
      std::istringstream values(line.substr(line.find(' ', 5) + 1));
      std::vector<double> row;
      for (std::string v; values >> v;) row.push_back(std::strtod(v.c_str(), nullptr));
      fmuValues.push_back(row);
    }
  }
  EXPECT_TRUE(sawSundials && sawPlugin) << r.output;
  ASSERT_EQ(fmuValues.size(), static_cast<std::size_t>(steps)) << r.output;

  // The same calls on the native component (same tolerance, start and stop as the driver).
  const host::PluginRegistry plugins(host::PluginRegistry::defaultSearchPath());
  auto c = plugins.createComponent("rus6.plant");
  ASSERT_EQ(c->enterInitialization(1e-8, 0.0, steps * h), Status::ok) << c->lastMessage();
  ASSERT_EQ(c->exitInitialization(), Status::ok) << c->lastMessage();
  for (int k = 0; k < steps; ++k) {
    ASSERT_EQ(c->doStep(k * h, h), Status::ok) << c->lastMessage();
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      const ValueRef ref = static_cast<ValueRef>(std::stoul(d.vr(outputs[i])));
      double native = 0.0;
      ASSERT_EQ(c->getReal(&ref, 1, &native), Status::ok);
      EXPECT_EQ(fmuValues[k][i], native) << outputs[i] << " after step " << k + 1;  // bit-identical
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BothVersions, FmiDriver, ::testing::Values(3, 2),
                         [](const auto& info) { return "Fmi" + std::to_string(info.param); });

}  // namespace
}  // namespace mechsim::fmi::test
