// Third-party FMUs: the Modelica Association's Reference FMUs (FMI 2.0 and 3.0, Co-Simulation) run
// through the host and compared with what their own importer, fmusim, wrote for them. The folder is
// not part of the repository: give it with -DMECHSIM_REFERENCE_FMUS=DIR or the environment variable
// MECHSIM_REFERENCE_FMUS (the variable wins); without it every test here says it was skipped.
// DIR holds fmi2/NAME.fmu, fmi3/NAME.fmu and expected/NAME_fmiV_cs.csv (DIR/README.md).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <tuple>

#include "fmi_import_support.hpp"
#include "mechsim/fmi/import/imported_fmu.hpp"
#include "mechsim/host/error.hpp"

namespace mechsim::fmi::test {
namespace {

fs::path referenceFolder() {
  if (const char* env = std::getenv("MECHSIM_REFERENCE_FMUS"); env && *env) return env;
  return MECHSIM_REFERENCE_FMUS;
}

struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  }
};

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) {
    if (f.size() >= 2 && f.front() == '"' && f.back() == '"') f = f.substr(1, f.size() - 2);
    out.push_back(f);
  }
  return out;
}

Table readCsv(const fs::path& file) {
  Table t;
  std::ifstream in(file);
  std::string line;
  if (std::getline(in, line)) t.names = fields(line);
  while (std::getline(in, line))
    if (!line.empty()) t.rows.push_back(fields(line));
  return t;
}

class ReferenceFmu : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(ReferenceFmu, CoSimulationMatchesFmusim) {
  const fs::path folder = referenceFolder();
  if (folder.empty())
    GTEST_SKIP() << "skipped: no Reference FMUs given (set MECHSIM_REFERENCE_FMUS or -DMECHSIM_REFERENCE_FMUS=DIR)";
  const auto& [name, version] = GetParam();
  const fs::path fmu = folder / ("fmi" + std::to_string(version)) / (name + ".fmu");
  const fs::path expectedFile = folder / "expected" / (name + "_fmi" + std::to_string(version) + "_cs.csv");
  ASSERT_TRUE(fs::exists(fmu)) << fmu;
  ASSERT_TRUE(fs::exists(expectedFile)) << expectedFile;

  // fmusim's defaults: the DefaultExperiment, and (stop - start) / 500 where it gives no step.
  const FmuDescription d = inspectFmu(fmu).description;
  const double start = d.startTime.value_or(0.0), stop = d.stopTime.value_or(1.0);
  const double step = d.stepSize.value_or((stop - start) / 500);
  const fs::path dir = scratchDir();
  std::ostringstream text;
  text.precision(17);
  text << "experiment: {start: " << start << ", stop: " << stop << ", step: " << step << "}\n"
       << "components:\n  - {name: m, kind: fmu, file: '" << fmu.string() << "'}\n";
  const host::Scenario s = host::loadScenario(writeText(dir / "reference.yaml", text.str()));
  host::Diagram diagram = host::Diagram::build(s, plugins());
  MemorySink sink;
  const Table expected = readCsv(expectedFile);
  std::size_t rows = expected.rows.size();
  try {
    host::runDiagram(diagram, sink);
  } catch (const host::HostError& e) {
    // Stair asks to end the simulation in its step to 9 s: fmusim stops there and records the row at
    // 9 s; the host stops the run with an error naming the request, keeping the rows before.
    ASSERT_NE(std::string(e.what()).find("the FMU asks to end the simulation"), std::string::npos) << e.what();
    EXPECT_EQ(name, "Stair");
    rows = expected.rows.size() - 1;
  }
  ASSERT_EQ(sink.times().size(), rows);
  // Every output the host records (all but String ones by default) against fmusim's column: Float64,
  // Int64, Boolean and Enumeration values as numbers (a row holds them so; fmusim prints an
  // enumeration's value). Tolerance: both importers make the same calls with the same step sizes,
  // so the FMU computes the same numbers; fmusim prints 16 or 17 significant digits, hence 1e-15
  // relative (+1e-15 absolute).
  std::size_t compared = 0;
  for (const auto& v : diagram.instances()[0].component->info().variables) {
    if (v.causality != Causality::output || v.type == VariableType::string) continue;
    const std::size_t c = expected.column(v.name);
    ASSERT_LT(c, expected.names.size()) << "fmusim did not record output '" << v.name << "'";
    const auto values = sink.column("m." + v.name + " [" + (v.unit.empty() ? "1" : v.unit) + "]");
    for (std::size_t r = 0; r < values.size(); ++r) {
      const double want = std::strtod(expected.rows[r][c].c_str(), nullptr);  // subnormals too
      ASSERT_NEAR(values[r], want, 1e-15 * (1 + std::abs(want))) << v.name << " at t = " << sink.times()[r];
    }
    ++compared;
  }
  for (std::size_t r = 0; r < sink.times().size(); ++r)
    ASSERT_NEAR(sink.times()[r], std::strtod(expected.rows[r][0].c_str(), nullptr), 1e-12) << "row " << r;
  RecordProperty("compared_outputs", static_cast<int>(compared));
}

INSTANTIATE_TEST_SUITE_P(Fmi, ReferenceFmu,
                         ::testing::Combine(::testing::Values("BouncingBall", "Dahlquist", "Feedthrough", "Stair"),
                                            ::testing::Values(3, 2)),
                         [](const ::testing::TestParamInfo<std::tuple<std::string, int>>& p) {
                           return std::get<0>(p.param) + "_fmi" + std::to_string(std::get<1>(p.param));
                         });

}  // namespace
}  // namespace mechsim::fmi::test
