// Every malformed scenario gives its own message naming file:line and the element that is wrong.
// Line numbers are those of the YAML text in each test (counted from 1).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "host_test_support.hpp"
#include "mechsim/host/diagram.hpp"
#include "mechsim/host/error.hpp"
#include "mechsim/host/scenario.hpp"

namespace mechsim::host::test {
namespace {

using ::testing::HasSubstr;

// Loads `yaml` from a file and builds the diagram with the fixture plugins; returns the error.
std::string errorOf(const std::string& yaml, std::string& file) {
  file = writeFile(scratchDir() / "case.yaml", yaml).string();
  try {
    Diagram::build(loadScenario(file), fixturePlugins());
  } catch (const HostError& e) {
    return e.what();
  }
  ADD_FAILURE() << "scenario was accepted:\n" << yaml;
  return "";
}

const std::string kExperiment = "experiment: {start: 0, stop: 1, step: 0.25}\n";

// Each row: what is wrong, the scenario text, and what its message must contain, where `@` stands for
// the file's path (a message names file:line, and a second place where there is one).
TEST(ScenarioErrors, EachMistakeIsNamedWithItsLine) {
  const std::string source = "  - {name: src, kind: fixture.source}\n";
  const struct {
    const char* what;
    std::string yaml;
    std::vector<std::string> messages;
  } cases[] = {
      {"missing key", "experiment:\n  start: 0\n  stop: 1\ncomponents:\n  - {name: a, kind: fixture.source}\n",
       {"@:2: experiment: missing key 'step'"}},
      {"missing kind", kExperiment + "components:\n  - name: a\n    parameters: {slope: 2}\n",
       {"@:3: component 'a': missing key 'kind'"}},
      {"unknown kind", kExperiment + "components:\n  - {name: a, kind: fixture.source}\n  - {name: b, kind: fixture.nope}\n",
       {"@:4: component 'b': unknown component kind 'fixture.nope'", "known kinds: fixture.source, fixture.gain"}},
      {"unknown variable in a connection",
       kExperiment + "components:\n" + source + "  - {name: g, kind: fixture.gain}\nconnections:\n  - src.y0 -> g.u0\n"
                     "  - src.y1 -> g.nope\n",
       {"@:7: connection 'src.y1 -> g.nope': component 'g' (kind fixture.gain) has no variable or port 'nope' "
        "(ports: in, out; inputs: u0, u1; outputs: y0, y1)"}},
      {"unknown component in a connection", kExperiment + "components:\n" + source + "connections:\n  - src.y0 -> nobody.u\n",
       {"@:5: connection 'src.y0 -> nobody.u': no component 'nobody' (components: src)"}},
      {"port width mismatch",
       kExperiment + "components:\n" + source + "  - {name: i, kind: fixture.integrator}\nconnections:\n  - src.out -> i.in\n",
       {"@:6: connection 'src.out -> i.in': width mismatch: 'src.out' has 2 element(s), 'i.in' has 1"}},
      {"connection from an input",
       kExperiment + "components:\n  - {name: g, kind: fixture.gain}\n  - {name: i, kind: fixture.integrator}\n"
                     "connections:\n  - g.u0 -> i.u\n",
       {"@:6: connection 'g.u0 -> i.u': 'g.u0' is an input; a connection must start at an output"}},
      {"input connected twice",
       kExperiment + "components:\n" + source + "  - {name: i, kind: fixture.integrator}\nconnections:\n  - src.y0 -> i.u\n"
                     "  - src.y1 -> i.u\n",
       {"@:7: connection 'src.y1 -> i.u': input 'i.u' is already connected at @:6"}},
      {"duplicate component name",
       kExperiment + "components:\n  - name: a\n    kind: fixture.source\n  - name: a\n    kind: fixture.gain\n",
       {"@:5: duplicate component name 'a' (first defined at @:3)"}},
      // The cycle may be reported from any of its elements; each hop must appear in signal direction.
      {"feedthrough cycle",
       kExperiment + "components:\n  - {name: g1, kind: fixture.gain}\n  - {name: g2, kind: fixture.gain}\n"
                     "connections:\n  - g1.out -> g2.in\n  - g2.out -> g1.in\n",
       {"algebraic loop: direct-feedthrough cycle", "g1.y0 -> g2.u0", "g2.u0 -> g2.y0", "g2.y0 -> g1.u0",
        "g1.u0 -> g1.y0", "@:6", "@:7"}},
      {"step not positive", "experiment:\n  stop: 1\n  step: 0\ncomponents:\n  - {name: a, kind: fixture.source}\n",
       {"@:3: experiment.step must be > 0, got 0"}},
      {"step that does not divide the span",
       "experiment:\n  stop: 1\n  step: 0.3\ncomponents:\n  - {name: a, kind: fixture.source}\n",
       {"@:3: experiment: stop - start = 1 s is not a whole number of steps of 0.29999"}},
      {"YAML syntax", kExperiment + "components:\n  - {name: a, kind: fixture.source\nconnections: []\n",
       {"@:", "YAML syntax error"}},
      {"misspelt key", kExperiment + "components:\n  - {name: a, kind: fixture.source}\nrecrod: [a.y0]\n",
       {"@:4: scenario: unknown key 'recrod'"}},
      {"unknown parameter",
       kExperiment + "components:\n  - name: a\n    kind: fixture.source\n    parameters:\n      slope: 2\n      slop: 3\n",
       {"@:7: component 'a' (kind fixture.source): no parameter 'slop' (parameters: slope, phase)"}},
      {"output set as a parameter", kExperiment + "components:\n  - {name: a, kind: fixture.source, parameters: {y0: 1}}\n",
       {"@:3: component 'a' (kind fixture.source): 'y0' is an output"}},
      {"degrees for a quantity that is no angle",
       kExperiment + "components:\n  - {name: a, kind: fixture.source, parameters: {slope_deg: 1}}\n",
       {"@:3: component 'a' (kind fixture.source): 'slope_deg' converts degrees to radians, but 'slope' has unit '1'"}},
      {"unknown recorded variable",
       kExperiment + "components:\n  - {name: a, kind: fixture.source}\nrecord:\n  - a.y0\n  - a.y9\n",
       {"@:6: record 'a.y9': component 'a' (kind fixture.source) has no variable or port"}},
      {"unknown parameter set", kExperiment + "components:\n  - name: s\n    kind: fixture.sets\n    parameter_set: thesys\n",
       {"@:5: component 's' (kind fixture.sets): unknown parameter set 'thesys' (sets: default, thesis)"}},
      {"parameter set for a kind without one",
       kExperiment + "components:\n  - {name: g, kind: fixture.gain, parameter_set: thesis}\n",
       {"@:3: component 'g' (kind fixture.gain): this kind has no 'parameter_set' parameter"}},
  };
  for (const auto& c : cases) {
    std::string file;
    const std::string e = errorOf(c.yaml, file);
    for (std::string expected : c.messages) {
      for (auto at = expected.find('@'); at != std::string::npos; at = expected.find('@', at + file.size()))
        expected.replace(at, 1, file);
      EXPECT_THAT(e, HasSubstr(expected)) << c.what << ":\n" << c.yaml;
    }
  }
}

TEST(ScenarioErrors, OverrideOfUnknownComponent) {
  Scenario s = parseScenario(kExperiment + "components:\n  - {name: a, kind: fixture.source}\n", "x.yaml");
  try {
    applyOverride(s, "b.slope=2");
    FAIL() << "override accepted";
  } catch (const HostError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--set b.slope=2: no component 'b' in x.yaml"));
  }
  EXPECT_THROW(applyOverride(s, "aslope=2"), HostError);
}

// A value of the wrong type names the variable, its type and the value given; so does a connection
// or record the host cannot make of a typed variable. Each row: the components and connections
// (after the experiment), and the message expected.
TEST(ScenarioErrors, ValueOfTheWrongType) {
  const std::string t = "  - {name: t, kind: fixture.typed, ";
  const std::string two = "  - {name: a, kind: fixture.typed}\n  - {name: b, kind: fixture.typed}\n";
  const struct {
    std::string yaml, message;
  } cases[] = {
      {"  - {name: g, kind: fixture.gain, parameters: {k: abc}}\n",
       ":3: component 'g' (kind fixture.gain): 'k' is Float64, but 'abc' is not a finite number"},
      {t + "parameters: {count: 2.5}}\n", ":3: component 't' (kind fixture.typed): 'count' is Int64, but '2.5' is not a whole number"},
      {t + "parameters: {count: 9223372036854775808}}\n", "'count' is Int64, but '9223372036854775808' is not a whole number"},
      {t + "parameters: {enabled: yes}}\n", "'enabled' is Boolean, but 'yes' is neither true nor false"},
      {t + "parameters: {mode: medium}}\n", "'mode' is Enumeration, but 'medium' is none of its items (slow, fast)"},
      {t + "parameters: {mode: 1}}\n", "'mode' is Enumeration, but '1' is none of its items (slow, fast)"},
      {t + "parameters: {count_deg: 3}}\n", "'count_deg' converts degrees to radians, but 'count' has type Int64"},
      {t + "parameters: {count: [1, 2]}}\n", ":3: component 't': parameter 'count' must be a single value, not a collection"},
      {two + "connections: [a.total -> b.flag]\n",
       ":5: connection 'a.total -> b.flag': type mismatch: output 'a.total' is Int64, input 'b.flag' is Boolean"},
      {two + "connections: [a.mode_out -> b.n]\n",
       "type mismatch: output 'a.mode_out' is Enumeration (slow, fast), input 'b.n' is Int64"},
      {two + "connections: [a.label_out -> b.n]\n",
       "type mismatch: output 'a.label_out' is String, input 'b.n' is Int64"},
  };
  for (const auto& c : cases) {
    std::string file;
    EXPECT_THAT(errorOf(kExperiment + "components:\n" + c.yaml, file), HasSubstr(c.message)) << c.yaml;
  }
}

// Stricter than yaml-cpp: one document, no duplicate key at any level (yaml-cpp keeps the first),
// no quoted value left open (yaml-cpp closes it at the end), and a time grid whose every
// t_k = start + k step is a distinct double with k exact.
// A key whose value, with its aliases expanded, holds 10^10 scalars.
std::string billionValues() {
  std::string yaml = "x0: &a0 [v, v, v, v, v, v, v, v, v, v]\n";
  for (int i = 1; i < 10; ++i) {
    const std::string prev = "*a" + std::to_string(i - 1);
    yaml += "x" + std::to_string(i) + ": &a" + std::to_string(i) + " [" + prev;
    for (int k = 1; k < 10; ++k) yaml += ", " + prev;
    yaml += "]\n";
  }
  return yaml;
}

TEST(ScenarioErrors, StrictReader) {
  const std::string one = "components:\n  - {name: a, kind: fixture.source}\n";
  const struct {
    std::string yaml, message;
  } cases[] = {
      {kExperiment + "experiment: {start: 0, stop: 2, step: 0.5}\n" + one, ":2: duplicate key 'experiment' (first at line 1)"},
      {kExperiment + "components:\n  - {name: a, kind: fixture.source, kind: fixture.gain}\n",
       ":3: duplicate key 'kind' (first at line 3)"},
      {kExperiment + "components:\n  - name: a\n    kind: fixture.source\n    parameters: {slope: 1, slope: 2}\n",
       ":5: duplicate key 'slope' (first at line 5)"},
      {kExperiment + one + "---\n" + kExperiment + one, ":4: a second YAML document starts here"},
      // yaml-cpp 0.7 alone would loop for ever on a stray ',' (at the start, or after a block).
      {", " + kExperiment + one, ":1: YAML syntax error: no value can start with ','"},
      {"- a\n, b\n", ":2: YAML syntax error: no value can start with ','"},
      // Nesting that would overflow a recursive parser's stack.
      {"components: " + std::string(100000, '[') + "\n", ":1: values nested more than 64 levels deep"},
      // An alias inside its own anchor: a cycle.
      {"x: &a [v, *a]\n" + kExperiment + one, ":1: values nested more than 64 levels deep (an alias inside its own anchor?)"},
      // Aliases of aliases: 10^10 values once expanded, in a text of 300 bytes.
      {billionValues() + kExperiment + one, ": more than 1000000 values once aliases are expanded"},
      {kExperiment + one + "output: 'results.csv\n", ":4: quoted value without its closing ' before the end of the file"},
      {kExperiment + one + "output: \"results.csv\n", ":4: quoted value without its closing \" before the end of the file"},
      {"experiment: {start: 0, stop: 1e30, step: 1}\n" + one,
       ":1: experiment: (stop - start) / step = 1e+30 steps, more than 2^53: the step index is not exact"},
      {"experiment: {start: 1e17, stop: 1.00000000000001e17, step: 1}\n" + one,
       ":1: experiment: a step of 1 s is below 4 times the spacing of doubles (16 s) at t = 1.0000000000000099e+17 s"},
  };
  for (const auto& c : cases) {
    std::string file;
    EXPECT_THAT(errorOf(c.yaml, file), HasSubstr(file + c.message)) << c.yaml;
  }
  // Quotes that close, a quote inside '' and an escaped one inside "", are accepted.
  EXPECT_NO_THROW(parseScenario(kExperiment + one + "output: 'it''s.csv'\n", "q.yaml"));
  EXPECT_NO_THROW(parseScenario(kExperiment + one + "output: \"a\\\"b.csv\"\n", "q.yaml"));
}

TEST(ScenarioErrors, ScenarioFileThatIsNotOne) {
  // Not read until memory runs out: a device, a folder, a file beyond 16 MiB (sparse, so cheap).
  const fs::path dir = scratchDir();
  const fs::path big = dir / "big.yaml";
  writeFile(big, kExperiment);
  fs::resize_file(big, (16u << 20) + 1);
  for (const auto& [file, message] : std::vector<std::pair<fs::path, std::string>>{
           {"/dev/zero", "is not a regular file"},
           {dir, "is not a regular file"},
           {dir / "missing.yaml", "does not exist"},
           {big, "has 16777217 bytes, more than the 16 MiB it may have"}}) {
    try {
      loadScenario(file);
      ADD_FAILURE() << file << " accepted";
    } catch (const HostError& e) {
      EXPECT_EQ(std::string(e.what()), "scenario file '" + file.string() + "' " + message);
    }
  }
}

TEST(ScenarioErrors, OverrideOfTheWrongType) {
  for (const auto& [assignment, message] : std::vector<std::pair<std::string, std::string>>{
           {"t.count=1.5", "'count' is Int64, but '1.5' is not a whole number"},
           {"t.enabled=1", "'enabled' is Boolean, but '1' is neither true nor false"},
           {"t.mode=Fast", "'mode' is Enumeration, but 'Fast' is none of its items (slow, fast)"}}) {
    Scenario s = parseScenario(kExperiment + "components:\n  - {name: t, kind: fixture.typed}\n", "x.yaml");
    applyOverride(s, assignment);
    try {
      Diagram::build(s, fixturePlugins());
      ADD_FAILURE() << assignment << " accepted";
    } catch (const HostError& e) {
      EXPECT_THAT(e.what(), HasSubstr("--set " + assignment + ": component 't' (kind fixture.typed): " + message));
    }
  }
}

}  // namespace
}  // namespace mechsim::host::test
