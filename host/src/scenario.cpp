#include "mechsim/host/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "mechsim/host/error.hpp"
#include "strict_yaml.hpp"
#include "yaml_reader.hpp"

namespace mechsim::host {

namespace {

// Communication points are start + k*step; a partial last step would break fixed-step components.
bool wholeSteps(const Experiment& e) {
  const double steps = (e.stop - e.start) / e.step;
  return std::abs(steps - std::round(steps)) <= 1e-9 * std::max(1.0, steps);
}

// "" if every t_k = start + k step (k = 0 … n) is a distinct double with k exact, else why not:
// more than 2^53 steps (k no longer exact), or a step below the spacing of doubles at the largest
// |t| (t + step == t, or unevenly rounded times).
std::string timeGridError(const Experiment& e) {
  std::ostringstream os;
  os.precision(17);
  const double steps = (e.stop - e.start) / e.step;
  if (!(steps <= 9007199254740992.0)) {
    os << "(stop - start) / step = " << steps << " steps, more than 2^53: the step index is not exact";
    return os.str();
  }
  const double largest = std::max(std::abs(e.start), std::abs(e.stop));
  const double spacing = std::nextafter(largest, INFINITY) - largest;
  if (!(e.step >= 4.0 * spacing)) {
    os << "a step of " << e.step << " s is below 4 times the spacing of doubles (" << spacing << " s) at t = "
       << largest << " s: the times t = start + k step cannot be told apart";
    return os.str();
  }
  return {};
}

const std::string kDegSuffix = "_deg";

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

bool validInstanceName(const std::string& name) {
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

Experiment readExperiment(const YamlReader& r, const YAML::Node& n) {
  r.expectMap(n, "experiment");
  r.onlyKeys(n, "experiment", {"start", "stop", "step", "tolerance"});
  Experiment e;
  e.where = r.at(n);
  if (n["start"]) e.start = r.number(n["start"], "experiment.start");
  const YAML::Node stop = r.required(n, "stop", "experiment");
  const YAML::Node step = r.required(n, "step", "experiment");
  e.stop = r.number(stop, "experiment.stop");
  e.step = r.number(step, "experiment.step");
  if (n["tolerance"]) {
    e.tolerance = r.number(n["tolerance"], "experiment.tolerance");
    if (e.tolerance <= 0.0) r.fail(n["tolerance"], "experiment.tolerance must be > 0");
  }
  std::ostringstream os;
  os.precision(17);
  if (e.step <= 0.0) {
    os << "experiment.step must be > 0, got " << e.step;
    r.fail(step, os.str());
  }
  if (e.stop <= e.start) {
    os << "experiment.stop (" << e.stop << ") must be greater than experiment.start (" << e.start << ")";
    r.fail(stop, os.str());
  }
  if (const std::string grid = timeGridError(e); !grid.empty()) r.fail(step, "experiment: " + grid);
  if (!wholeSteps(e)) {
    os << "experiment: stop - start = " << e.stop - e.start << " s is not a whole number of steps of "
       << e.step << " s";
    r.fail(step, os.str());
  }
  return e;
}

ParameterSpec parameter(const std::string& key, std::string text, std::string where) {
  const std::string name = parameterVariable(key);
  return {name, std::move(text), name != key, std::move(where)};
}

ComponentSpec readComponent(const YamlReader& r, const YAML::Node& n, std::size_t index) {
  const std::string what = "components[" + std::to_string(index) + "]";
  r.expectMap(n, what);
  r.onlyKeys(n, what, {"name", "kind", "file", "parameters", "parameter_set", "isolation"});
  ComponentSpec c;
  c.where = r.at(n);
  c.name = r.text(r.required(n, "name", what), what + ".name");
  if (!validInstanceName(c.name))
    r.fail(n["name"], what + ": component name '" + c.name +
                          "' must be letters, digits and '_' and not start with a digit ('.' separates the variable)");
  const std::string self = "component '" + c.name + "'";
  c.kind = r.text(r.required(n, "kind", self), self + ": kind");
  const bool fmu = c.kind == kFmuKind;
  if (fmu) c.file = r.text(r.required(n, "file", self + " (kind fmu)"), self + ": file");
  else if (n["file"]) r.fail(n["file"], self + ": 'file' names an FMU and is only for kind fmu (this is kind " + c.kind + ")");
  if (const YAML::Node set = n["parameter_set"]) {
    c.parameterSet = r.text(set, self + ": parameter_set");
    c.parameterSetWhere = r.at(set);
  }
  if (const YAML::Node isolation = n["isolation"]) {
    const std::string mode = r.text(isolation, self + ": isolation");
    if (mode != "in-process" && mode != "process")
      r.fail(isolation, self + ": isolation must be 'in-process' (the default) or 'process' (a worker process of its "
                               "own), got '" + mode + "'");
    c.isolation = mode == "process" ? Isolation::process : Isolation::inProcess;
  }
  if (const YAML::Node params = n["parameters"]) {
    r.expectMap(params, self + ": parameters");
    std::map<std::string, std::string> seen;  // name -> where, to refuse `p` and `p_deg` together
    for (const auto& kv : params) {
      const std::string key = r.text(kv.first, self + ": parameter name");
      if (!kv.second.IsScalar())
        r.fail(kv.second, self + ": parameter '" + key + "' must be a single value, not a collection");
      ParameterSpec p = parameter(key, kv.second.Scalar(), r.at(kv.first));
      if (auto it = seen.find(p.name); it != seen.end())
        r.fail(kv.first, self + ": parameter '" + p.name + "' is given twice (also at " + it->second + ")");
      seen.emplace(p.name, p.where);
      c.parameters.push_back(std::move(p));
    }
  }
  return c;
}

ConnectionSpec readConnection(const YamlReader& r, const YAML::Node& n, std::size_t index) {
  const std::string what = "connections[" + std::to_string(index) + "]";
  const std::string s = r.text(n, what);
  const auto arrow = s.find("->");
  ConnectionSpec c{trim(s.substr(0, arrow)), arrow == std::string::npos ? "" : trim(s.substr(arrow + 2)), r.at(n)};
  auto valid = [](const std::string& end) {
    const auto dot = end.find('.');
    return dot != std::string::npos && dot > 0 && dot + 1 < end.size();
  };
  if (arrow == std::string::npos || !valid(c.from) || !valid(c.to))
    r.fail(n, what + ": '" + s + "' is not of the form 'component.output -> component.input'");
  return c;
}

Scenario readScenario(const YamlReader& r, const YAML::Node& root, const std::string& file) {
  if (!root.IsMap()) throw HostError(file + ":1: a scenario must be a mapping with keys experiment, components, ...");
  r.onlyKeys(root, "scenario", {"experiment", "components", "connections", "record", "output"});
  Scenario s;
  s.file = file;
  s.experiment = readExperiment(r, r.required(root, "experiment", "scenario"));

  const YAML::Node components = r.required(root, "components", "scenario");
  r.expectSequence(components, "components");
  if (components.size() == 0) r.fail(components, "components: the scenario has no components");
  std::map<std::string, std::string> names;  // name -> where
  for (std::size_t i = 0; i < components.size(); ++i) {
    ComponentSpec c = readComponent(r, components[i], i);
    if (auto it = names.find(c.name); it != names.end())
      r.fail(components[i]["name"], "duplicate component name '" + c.name + "' (first defined at " + it->second + ")");
    names.emplace(c.name, c.where);
    s.components.push_back(std::move(c));
  }
  if (const YAML::Node connections = root["connections"]) {
    r.expectSequence(connections, "connections");
    for (std::size_t i = 0; i < connections.size(); ++i) s.connections.push_back(readConnection(r, connections[i], i));
  }
  if (const YAML::Node record = root["record"]) {
    r.expectSequence(record, "record");
    for (std::size_t i = 0; i < record.size(); ++i)
      s.records.push_back({r.text(record[i], "record[" + std::to_string(i) + "]"), r.at(record[i])});
  }
  if (const YAML::Node output = root["output"]) {
    s.output = r.text(output, "output");
    s.outputWhere = r.at(output);
  }
  return s;
}

}  // namespace

Scenario parseScenario(const std::string& text, const std::string& fileName) {
  const YAML::Node root = loadStrictYaml(text, fileName);
  try {
    return readScenario(YamlReader(fileName), root, fileName);
  } catch (const YAML::Exception& e) {  // e.g. a key that is itself a collection
    throw HostError(fileName + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

Scenario loadScenario(const std::filesystem::path& file) {
  Scenario s = parseScenario(readYamlFile(file, "scenario file"), file.string());
  s.file = file;
  return s;
}

void applyStop(Scenario& scenario, const std::string& stopText) {
  Experiment& e = scenario.experiment;
  Experiment shortened = e;
  std::ostringstream os;
  os.precision(17);
  os << "--stop " << stopText << ": ";
  if (!parseDouble(trim(stopText), shortened.stop)) throw HostError(os.str() + "not a finite number");
  if (shortened.stop <= e.start) {
    os << "must be greater than experiment.start (" << e.start << " s)";
    throw HostError(os.str());
  }
  if (const std::string grid = timeGridError(shortened); !grid.empty()) throw HostError(os.str() + grid);
  if (!wholeSteps(shortened)) {
    os << "stop - start is not a whole number of steps of " << e.step << " s";
    throw HostError(os.str());
  }
  e.stop = shortened.stop;
}

void applyOverride(Scenario& scenario, const std::string& assignment) {
  const std::string where = "--set " + assignment;
  const auto eq = assignment.find('=');
  const std::string target = trim(assignment.substr(0, eq));
  const auto dot = target.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 == target.size())
    throw HostError(where + ": expected component.parameter=value");
  const std::string component = target.substr(0, dot);
  const std::string key = target.substr(dot + 1);
  const std::string valueText = trim(assignment.substr(eq + 1));
  for (auto& c : scenario.components) {
    if (c.name != component) continue;
    if (key == "parameter_set") {  // a named set, as in the file
      c.parameterSet = valueText;
      c.parameterSetWhere = where;
      return;
    }
    ParameterSpec p = parameter(key, valueText, where);
    for (auto& existing : c.parameters) {
      if (existing.name == p.name) {
        existing = p;
        return;
      }
    }
    c.parameters.push_back(p);
    return;
  }
  throw HostError(where + ": no component '" + component + "' in " + scenario.file.string());
}

std::string parameterVariable(const std::string& key) {
  if (key.size() > kDegSuffix.size() && key.compare(key.size() - kDegSuffix.size(), kDegSuffix.size(), kDegSuffix) == 0)
    return key.substr(0, key.size() - kDegSuffix.size());
  return key;
}

std::filesystem::path fmuFile(const Scenario& scenario, const ComponentSpec& component) {
  return component.file.is_absolute() ? component.file : scenario.file.parent_path() / component.file;
}

}  // namespace mechsim::host
