// Typed variables through FMUs: the host test fixture `fixture.typed` (one variable of every type,
// tests/host/fixtures) exported as FMI 3.0 and 2.0 and imported again. String and Enumeration values
// round-trip, a String survives the FMU state (get + serialize, deserialize + set), and FMI 2.0's
// 32-bit Integer is a clear error wherever a value does not fit: at export, when the host sets one,
// when the FMU reads one out, and in an imported modelDescription.xml.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "fmi_import_support.hpp"
#include "mechsim/fmi/import/imported_fmu.hpp"
#include "mechsim/host/variable_lookup.hpp"

namespace mechsim::fmi::test {
namespace {

const VariableInfo& variable(const Component& c, const std::string& name) {
  const VariableInfo* v = host::findVariable(c.info(), name);
  if (v == nullptr) throw std::invalid_argument("the FMU has no variable '" + name + "'");
  return *v;
}

std::string text(Component& c, const std::string& name) {
  const char* value = nullptr;
  EXPECT_EQ(c.getString(&variable(c, name).valueRef, 1, &value), Status::ok) << c.lastMessage();
  return value != nullptr ? value : "(null)";
}

Status setText(Component& c, const std::string& name, const char* value) {
  return c.setString(&variable(c, name).valueRef, 1, &value);
}

std::int64_t integer(Component& c, const std::string& name) {
  std::int64_t n = -1;
  EXPECT_EQ(c.getInt64(&variable(c, name).valueRef, 1, &n), Status::ok) << c.lastMessage();
  return n;
}

Status setInteger(Component& c, const std::string& name, std::int64_t n) {
  return c.setInt64(&variable(c, name).valueRef, 1, &n);
}

void start(Component& c) {
  ASSERT_EQ(c.enterInitialization(1e-8, 0.0, 1.0), Status::ok) << c.lastMessage();
  ASSERT_EQ(c.exitInitialization(), Status::ok) << c.lastMessage();
}

class TypedFmu : public ::testing::TestWithParam<int> {
 protected:
  int version() const { return GetParam(); }
  CommandResult exportTyped(const fs::path& fmu, const std::string& extra) const {
    return runMechsim("export-fmu fixture.typed -o '" + fmu.string() + "' --fmi-version " + std::to_string(version()) +
                      " --plugin-path '" MECHSIM_HOST_FIXTURE_DIR "' " + extra);
  }
  // The exported FMU, as a component; `dir` holds the file.
  std::shared_ptr<Component> imported(const fs::path& dir, const std::string& extra = "") const {
    const fs::path fmu = dir / "typed.fmu";
    const CommandResult r = exportTyped(fmu, extra);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return importFmu(fmu, "t").component;
  }
};

TEST_P(TypedFmu, StringAndEnumerationValuesRoundTrip) {
  const fs::path dir = scratchDir();
  const auto exported = imported(dir, "--set label=exported --set mode=fast");
  // The exported start values are the FMU's own.
  start(*exported);
  EXPECT_EQ(text(*exported, "label_out"), "exported");
  EXPECT_EQ(integer(*exported, "mode_out"), 1);

  const auto fmu = importFmu(dir / "typed.fmu", "t").component;
  Component& c = *fmu;
  // The variable table from modelDescription.xml: types, items and the exported start values.
  const VariableInfo& mode = variable(c, "mode");
  ASSERT_EQ(mode.type, VariableType::enumeration);
  ASSERT_EQ(mode.items.size(), 2u);
  EXPECT_EQ(mode.items[0].name, "slow");
  EXPECT_EQ(mode.items[0].value, 0);
  EXPECT_EQ(mode.items[1].name, "fast");
  EXPECT_EQ(mode.items[1].value, 1);
  EXPECT_EQ(std::get<std::int64_t>(mode.start), 1);
  ASSERT_EQ(variable(c, "label").type, VariableType::string);
  EXPECT_EQ(std::get<std::string>(variable(c, "label").start), "exported");
  EXPECT_EQ(variable(c, "mode_out").type, VariableType::enumeration);
  // Values with spaces, commas, quotes, XML metacharacters and UTF-8 pass unchanged.
  const char* label = "two words, \"quoted\" <&> \xc3\xa4\xc3\xb6";
  ASSERT_EQ(setText(c, "label", label), Status::ok) << c.lastMessage();
  ASSERT_EQ(setInteger(c, "mode", 0), Status::ok) << c.lastMessage();
  start(c);
  EXPECT_EQ(text(c, "label_out"), label);
  EXPECT_EQ(integer(c, "mode_out"), 0);  // mode_in slow: mode
  ASSERT_EQ(setInteger(c, "mode_in", 1), Status::ok) << c.lastMessage();
  EXPECT_EQ(integer(c, "mode_out"), 1);  // feedthrough from mode_in fast
  // A value that is no item is refused before it reaches the FMU, naming the variable and its items.
  EXPECT_EQ(setInteger(c, "mode_in", 5), Status::error);
  EXPECT_NE(c.lastMessage().find("5 is no item of Enumeration 'mode_in' (slow, fast)"), std::string::npos)
      << c.lastMessage();
  ASSERT_EQ(c.doStep(0.0, 0.5), Status::ok) << c.lastMessage();
  EXPECT_EQ(integer(c, "mode_out"), 1);
  EXPECT_EQ(text(c, "label_out"), label);
}

TEST_P(TypedFmu, StringValuesSurviveTheFmuState) {
  const auto fmu = imported(scratchDir());
  Component& c = *fmu;
  ASSERT_TRUE(c.info().canGetAndSetState);
  start(c);
  ASSERT_EQ(setText(c, "note", "first"), Status::ok) << c.lastMessage();
  ASSERT_EQ(c.doStep(0.0, 0.25), Status::ok) << c.lastMessage();
  ASSERT_EQ(text(c, "last_note"), "first");
  ComponentState saved;  // fmiGetFMUState, serialized (fmu*_component.cpp)
  ASSERT_EQ(c.saveState(saved), Status::ok) << c.lastMessage();
  ASSERT_EQ(setText(c, "note", "second, and a longer one"), Status::ok) << c.lastMessage();
  ASSERT_EQ(c.doStep(0.25, 0.25), Status::ok) << c.lastMessage();
  ASSERT_EQ(text(c, "last_note"), "second, and a longer one");
  ASSERT_EQ(c.restoreState(saved), Status::ok) << c.lastMessage();  // deserialized, fmiSetFMUState
  EXPECT_EQ(text(c, "last_note"), "first");
  EXPECT_EQ(text(c, "note"), "first");
  EXPECT_EQ(integer(c, "steps"), 1);
  ASSERT_EQ(c.doStep(0.25, 0.25), Status::ok) << c.lastMessage();
  EXPECT_EQ(text(c, "last_note"), "first");
  EXPECT_EQ(integer(c, "steps"), 2);
}

// 5e9 = 2^32 + 705032704 needs more than 32 bits; 2^31 - 1 is the largest fmi2Integer.
constexpr std::int64_t kBeyond32Bits = 5000000000;
constexpr std::int64_t kLargestInt32 = 2147483647;

TEST_P(TypedFmu, IntegersBeyond32BitsAreAnErrorInFmi2Only) {
  const fs::path dir = scratchDir();
  const CommandResult big = exportTyped(dir / "big.fmu", "--set count=" + std::to_string(kBeyond32Bits));
  if (version() == 3) {
    ASSERT_EQ(big.exitCode, 0) << big.output;
    const auto fmu = importFmu(dir / "big.fmu", "t").component;
    start(*fmu);
    EXPECT_EQ(integer(*fmu, "total"), kBeyond32Bits);  // count + n, n = 0
    return;
  }
  EXPECT_EQ(big.exitCode, 1) << big.output;
  EXPECT_NE(big.output.find("Int64 'count': start value 5000000000 is beyond the 32 bits of an FMI 2.0 Integer"),
            std::string::npos)
      << big.output;

  const auto fmu = imported(dir, "--set count=" + std::to_string(kLargestInt32));
  Component& c = *fmu;
  // The host refuses to set a value the FMU's fmi2SetInteger cannot take.
  EXPECT_EQ(setInteger(c, "n", kBeyond32Bits), Status::error);
  EXPECT_NE(c.lastMessage().find("setInt64: 5000000000 for Int64 'n' is beyond the 32 bits of an FMI 2.0 Integer"),
            std::string::npos)
      << c.lastMessage();
  ASSERT_EQ(setInteger(c, "n", 1), Status::ok) << c.lastMessage();
  start(c);
  // total = 2^31 - 1 + 1 does not fit: the FMU's fmi2GetInteger refuses it and logs which variable.
  std::int64_t total = 0;
  EXPECT_EQ(c.getInt64(&variable(c, "total").valueRef, 1, &total), Status::error);
  EXPECT_NE(c.lastMessage().find("fmi2GetInteger: Int64 'total' (value reference " +
                                 std::to_string(variable(c, "total").valueRef) +
                                 ") holds 2147483648, beyond the 32 bits of an fmi2Integer"),
            std::string::npos)
      << c.lastMessage();

  // An FMI 2.0 modelDescription.xml with an Integer start beyond 32 bits is refused on import.
  auto entries = entriesOf(dir / "typed.fmu");
  entries["modelDescription.xml"] = replaced(entries["modelDescription.xml"], "start=\"2147483647\"", "start=\"2147483648\"");
  const fs::path edited = writeZip(dir / "edited.fmu", entries);
  try {
    importFmu(edited, "t");
    FAIL() << "an Integer start of 2^31 was accepted";
  } catch (const FmuError& e) {
    EXPECT_NE(std::string(e.what()).find("<Integer>: attribute 'start': '2147483648' is beyond the 32 bits of an FMI 2.0 "
                                         "Integer"),
              std::string::npos)
        << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Fmi, TypedFmu, ::testing::Values(3, 2),
                         [](const ::testing::TestParamInfo<int>& p) { return "fmi" + std::to_string(p.param); });

}  // namespace
}  // namespace mechsim::fmi::test
