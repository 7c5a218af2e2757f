// Broken FMUs, each built in the test from the hand-written FMU (or an exported one) with one defect,
// and the error each gets: it names the file and the element.
#include <gtest/gtest.h>

#include "fmi_import_support.hpp"
#include "mechsim/fmi/import/imported_fmu.hpp"

namespace mechsim::fmi::test {
namespace {

const std::string kBinary3 = "binaries/x86_64-linux/lag_gain.so";
const std::string kBinary2 = "binaries/linux64/lag_gain.so";

// The message importFmu throws for `fmu`, or "no error".
std::string importError(const fs::path& fmu) {
  try {
    importFmu(fmu, "broken");
  } catch (const FmuError& e) {
    return e.what();
  }
  return "no error";
}

class FmiBrokenFmu : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scratchDir();
    entries_ = entriesOf(lagGainFmu(3));
    xml_ = entries_.at("modelDescription.xml");
  }
  // The FMI 3.0 hand-written FMU with `entries` changed; the file is named after the test.
  fs::path with(const std::map<std::string, std::string>& entries) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return writeZip(dir_ / (std::string(info->name()) + ".fmu"), entries);
  }
  fs::path withXml(const std::string& xml) {
    auto entries = entries_;
    entries["modelDescription.xml"] = xml;
    return with(entries);
  }
  void expectError(const fs::path& fmu, const std::string& expected) {
    const std::string message = importError(fmu);
    EXPECT_NE(message.find(expected), std::string::npos) << "expected: " << expected << "\n     got: " << message;
    EXPECT_EQ(message.rfind("FMU '" + fmu.string() + "'", 0), 0u) << message;
  }

  fs::path dir_;
  std::map<std::string, std::string> entries_;
  std::string xml_;
};

TEST_F(FmiBrokenFmu, NotAZipArchive) {
  const fs::path f = writeText(dir_ / "text.fmu", "modelDescription.xml, but as plain text\n");
  expectError(f, "': not a zip archive (libzip: Not a zip archive); an FMU is a zip file");
}

TEST_F(FmiBrokenFmu, NoSuchFile) { expectError(dir_ / "missing.fmu", "': no such file"); }

TEST_F(FmiBrokenFmu, NoModelDescription) {
  expectError(with({{kBinary3, entries_.at(kBinary3)}}), "': no modelDescription.xml at the root of the archive");
}

TEST_F(FmiBrokenFmu, ZipSlipEntry) {
  auto entries = entries_;
  entries["../evil.txt"] = "x";
  expectError(with(entries), "': archive entry '../evil.txt' would be written outside the FMU's folder");
}

TEST_F(FmiBrokenFmu, MalformedXmlNamesTheLine) {
  // Line 7 of the file is the CoSimulation element; an unclosed attribute value breaks it.
  expectError(withXml(replaced(xml_, "<CoSimulation modelIdentifier=\"lag_gain\"", "<CoSimulation modelIdentifier=\"lag_gain")),
              "': modelDescription.xml:7: malformed XML: ");
}

TEST_F(FmiBrokenFmu, UnsupportedFmiVersion) {
  expectError(withXml(replaced(xml_, "fmiVersion=\"3.0\"", "fmiVersion=\"1.0\"")),
              "': modelDescription.xml:4: <fmiModelDescription>: fmiVersion '1.0' is not supported (this host imports "
              "FMI 3.0 and FMI 2.0)");
}

TEST_F(FmiBrokenFmu, ModelExchangeOnly) {
  expectError(withXml(replaced(xml_, "<CoSimulation ", "<ModelExchange ")),
              "': modelDescription.xml:4: <fmiModelDescription>: no <CoSimulation> element: the FMU offers Model "
              "Exchange only; this host imports Co-Simulation FMUs");
}

TEST_F(FmiBrokenFmu, ScheduledExecutionOnly) {
  expectError(withXml(replaced(xml_, "<CoSimulation ", "<ScheduledExecution ")),
              "no <CoSimulation> element: the FMU offers Scheduled Execution only; this host imports Co-Simulation FMUs");
}

TEST_F(FmiBrokenFmu, MissingAttribute) {
  expectError(withXml(replaced(xml_, "<Float64 name=\"u\" valueReference=\"3\"", "<Float64 name=\"u\"")),
              "': modelDescription.xml:17: <Float64 name=\"u\">: attribute 'valueReference' is missing");
}

TEST_F(FmiBrokenFmu, DuplicateValueReference) {
  expectError(withXml(replaced(xml_, "name=\"v\" valueReference=\"4\"", "name=\"v\" valueReference=\"3\"")),
              "modelDescription.xml:18: <Float64 name=\"v\">: valueReference 3 is also that of 'u'");
}

TEST_F(FmiBrokenFmu, DependencyOnNoVariable) {
  expectError(withXml(replaced(xml_, "<Output valueReference=\"7\"/>", "<Output valueReference=\"7\" dependencies=\"4 42\"/>")),
              "<Output>: dependencies: no variable has valueReference 42");
}

TEST_F(FmiBrokenFmu, NoBinaryForThisPlatform) {
  auto entries = entries_;
  entries.erase(kBinary3);
  entries.erase("binaries/x86_64-linux/");
  entries["binaries/x86_64-windows/lag_gain.dll"] = "MZ";
  expectError(with(entries), "': no binary for this platform (x86_64 Linux): binaries/x86_64-linux/lag_gain.so is "
                             "missing (binaries/ holds: x86_64-windows)");
}

TEST_F(FmiBrokenFmu, BinaryThatIsNoSharedLibrary) {
  auto entries = entries_;
  entries[kBinary3] = "not an ELF file";
  expectError(with(entries), "': binary binaries/x86_64-linux/lag_gain.so cannot be loaded: ");
}

TEST_F(FmiBrokenFmu, MissingExportedFunction) {
  // The FMI 2.0 build of the same model exports fmi2* functions only.
  auto entries = entries_;
  entries[kBinary3] = entriesOf(lagGainFmu(2)).at(kBinary2);
  expectError(with(entries), "': binary binaries/x86_64-linux/lag_gain.so does not export the FMI function 'fmi3GetVersion'");
}

TEST_F(FmiBrokenFmu, InstantiationTokenMismatchMakesInstantiateReturnNull) {
  expectError(withXml(replaced(xml_, "instantiationToken=\"{a5e0c1d2-lag-gain-fmi3}\"", "instantiationToken=\"{other}\"")),
              "': fmi3InstantiateCoSimulation returned NULL for instance 'broken'; the FMU logged: instantiationToken "
              "does not match {a5e0c1d2-lag-gain-fmi3}");
}

TEST_F(FmiBrokenFmu, GuidMismatchInFmi2MakesInstantiateReturnNull) {
  auto entries = entriesOf(lagGainFmu(2));
  entries["modelDescription.xml"] = replaced(entries["modelDescription.xml"], "guid=\"{a5e0c1d2-lag-gain-fmi2}\"", "guid=\"{x}\"");
  expectError(with(entries), "': fmi2Instantiate returned NULL for instance 'broken'; the FMU logged: guid {x} does not "
                             "match {a5e0c1d2-lag-gain-fmi2}");
}

TEST_F(FmiBrokenFmu, ExportedFmuWithAnEditedTokenIsRefusedByItsBinary) {
  // A mechsim FMU recomputes its token from the component it loads (fmi/README.md).
  const fs::path exported = dir_ / "pd.fmu";
  const CommandResult r = runMechsim("export-fmu controller.pd2 -o '" + exported.string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  auto entries = entriesOf(exported);
  const std::string xml = entries.at("modelDescription.xml");
  const auto at = xml.find("instantiationToken=\"") + 20;
  entries["modelDescription.xml"] = xml.substr(0, at) + "{0}" + xml.substr(xml.find('"', at));
  expectError(with(entries), "': fmi3InstantiateCoSimulation returned NULL for instance 'broken'; the FMU logged: "
                             "instantiate 'broken': instantiation token '{0}' does not match this FMU's");
}

}  // namespace
}  // namespace mechsim::fmi::test
