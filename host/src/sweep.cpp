#include "mechsim/host/sweep.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "mechsim/host/error.hpp"
#include "strict_yaml.hpp"
#include "yaml_reader.hpp"

namespace mechsim::host {

namespace {

const std::map<std::string, AxisKind> kAxisKinds = {
    {"values", AxisKind::values},   {"linspace", AxisKind::linspace}, {"logspace", AxisKind::logspace},
    {"uniform", AxisKind::uniform}, {"normal", AxisKind::normal},     {"cases", AxisKind::cases},
    {"disc", AxisKind::disc}};

const std::map<std::string, MetricKind> kMetricKinds = {
    {"max", MetricKind::max},   {"min", MetricKind::min},   {"max_abs", MetricKind::max_abs},
    {"final", MetricKind::final}, {"mean", MetricKind::mean}, {"rms", MetricKind::rms},
    {"integral", MetricKind::integral}};

// Columns of the results table other than the parameters and metrics.
const std::set<std::string> kTableColumns = {"case", "status", "message", "wall_time"};

std::string keyList(const std::map<std::string, AxisKind>& m) {
  std::string s;
  for (const auto& kv : m) s += (s.empty() ? "" : ", ") + kv.first;
  return s;
}

// "component.parameter" as `--set` takes it.
bool parameterName(const std::string& s) {
  const auto dot = s.find('.');
  return dot != std::string::npos && dot > 0 && dot + 1 < s.size() && s.find_first_of(" \t=,") == std::string::npos;
}

bool identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> commaFields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(trim(f));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

// [a, b, n]: two finite numbers and a whole number of points n >= 2.
std::vector<double> spaceArguments(const YamlReader& r, const YAML::Node& n, const std::string& what) {
  if (!n.IsSequence() || n.size() != 3) r.fail(n, what + " must be [first, last, count]");
  const double first = r.number(n[0], what + " first"), last = r.number(n[1], what + " last");
  const double count = r.number(n[2], what + " count");
  if (count < 2 || count > 1e6 || count != std::floor(count))
    r.fail(n[2], what + " count must be a whole number from 2 to 1000000, got '" + n[2].Scalar() + "'");
  return {first, last, count};
}

std::vector<std::vector<double>> linspace(double first, double last, std::size_t n) {
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < n; ++k)
    rows.push_back({k + 1 == n ? last : first + (last - first) * static_cast<double>(k) / static_cast<double>(n - 1)});
  return rows;
}

// Geometric spacing from first to last (numpy's geomspace): first * (last / first)^(k / (n - 1)),
// rounded to 15 significant digits so that pow's last-bit error does not show (100 * 8^(2/3) is
// 400, not 399.99999999999994).
std::vector<std::vector<double>> logspace(double first, double last, std::size_t n) {
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < n; ++k) {
    char text[32];
    std::snprintf(text, sizeof text, "%.15g", first * std::pow(last / first, static_cast<double>(k) / static_cast<double>(n - 1)));
    rows.push_back({k + 1 == n ? last : std::strtod(text, nullptr)});
  }
  return rows;
}

// `cases: file.csv`: a header of parameter names, then one row of numbers per case.
void readCasesFile(const YamlReader& r, const YAML::Node& n, const std::filesystem::path& sweepFile, SweepAxis& axis) {
  const std::string name = r.text(n, "cases");
  std::filesystem::path file = name;
  if (file.is_relative()) file = sweepFile.parent_path() / file;
  std::ifstream in(file);
  if (!in) r.fail(n, "cases file '" + file.string() + "' cannot be opened");
  std::string line;
  std::size_t lineNo = 0;
  while (std::getline(in, line) && trim(line).empty()) ++lineNo;
  ++lineNo;
  const std::string at = file.string() + ":";
  axis.parameters = commaFields(line);
  if (axis.parameters.empty() || (axis.parameters.size() == 1 && axis.parameters[0].empty()))
    r.fail(n, "cases file '" + file.string() + "' is empty (expected a header of parameter names)");
  for (const auto& p : axis.parameters)
    if (!parameterName(p))
      throw HostError(at + std::to_string(lineNo) + ": cases header: '" + p + "' is not a parameter name component.parameter");
  while (std::getline(in, line)) {
    ++lineNo;
    if (trim(line).empty()) continue;
    const std::vector<std::string> fields = commaFields(line);
    if (fields.size() != axis.parameters.size())
      throw HostError(at + std::to_string(lineNo) + ": " + std::to_string(fields.size()) + " values for the " +
                      std::to_string(axis.parameters.size()) + " parameters of the header");
    std::vector<double> row;
    for (std::size_t k = 0; k < fields.size(); ++k) {
      double v = 0.0;
      if (!parseDouble(fields[k], v))
        throw HostError(at + std::to_string(lineNo) + ": " + axis.parameters[k] + ": '" + fields[k] +
                        "' is not a finite number");
      row.push_back(v);
    }
    axis.rows.push_back(std::move(row));
  }
  if (axis.rows.empty()) r.fail(n, "cases file '" + file.string() + "' has a header but no case");
}

SweepAxis readAxis(const YamlReader& r, const YAML::Node& n, std::size_t index, const std::filesystem::path& sweepFile) {
  const std::string what = "vary[" + std::to_string(index) + "]";
  r.expectMap(n, what);
  r.onlyKeys(n, what, {"set", "values", "linspace", "logspace", "uniform", "normal", "cases", "disc"});
  SweepAxis a;
  a.where = r.at(n);
  std::string kindKey;
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    if (key == "set") continue;
    if (!kindKey.empty()) r.fail(kv.first, what + ": both '" + kindKey + "' and '" + key + "' (an axis has one of: " + keyList(kAxisKinds) + ")");
    kindKey = key;
  }
  if (kindKey.empty()) r.fail(n, what + ": no values (give one of: " + keyList(kAxisKinds) + ")");
  a.kind = kAxisKinds.at(kindKey);
  const YAML::Node v = n[kindKey];
  const std::string self = what + "." + kindKey;
  if (a.kind == AxisKind::cases) {
    if (n["set"]) r.fail(n["set"], what + ": a cases file names its parameters in its header, not with 'set'");
    readCasesFile(r, v, sweepFile, a);
    return a;
  }
  const YAML::Node set = r.required(n, "set", what);
  if (a.kind == AxisKind::disc) {
    if (!set.IsSequence() || set.size() != 2)
      r.fail(set, what + ".set: a disc sets two parameters, e.g. [traj.end.x, traj.end.y]");
    for (std::size_t k = 0; k < 2; ++k) a.parameters.push_back(r.text(set[k], what + ".set[" + std::to_string(k) + "]"));
    if (a.parameters[0] == a.parameters[1]) r.fail(set, what + ".set: the disc's two parameters are both '" + a.parameters[0] + "'");
  } else {
    a.parameters = {r.text(set, what + ".set")};
  }
  for (const auto& p : a.parameters)
    if (!parameterName(p)) r.fail(set, what + ".set: '" + p + "' is not of the form component.parameter");
  switch (a.kind) {
    case AxisKind::values:
      r.expectSequence(v, self);
      if (v.size() == 0) r.fail(v, self + " is empty");
      for (std::size_t k = 0; k < v.size(); ++k) a.rows.push_back({r.number(v[k], self + "[" + std::to_string(k) + "]")});
      break;
    case AxisKind::linspace:
    case AxisKind::logspace: {
      const std::vector<double> s = spaceArguments(r, v, self);
      if (a.kind == AxisKind::logspace && (s[0] <= 0 || s[1] <= 0))
        r.fail(v, self + ": first and last must be > 0 (geometric spacing)");
      const auto count = static_cast<std::size_t>(s[2]);
      a.rows = a.kind == AxisKind::linspace ? linspace(s[0], s[1], count) : logspace(s[0], s[1], count);
      break;
    }
    case AxisKind::uniform:
    case AxisKind::normal: {
      const bool uniform = a.kind == AxisKind::uniform;
      if (!v.IsSequence() || v.size() != 2) r.fail(v, self + (uniform ? " must be [low, high]" : " must be [mean, sd]"));
      const double p0 = r.number(v[0], self + (uniform ? " low" : " mean"));
      const double p1 = r.number(v[1], self + (uniform ? " high" : " sd"));
      if (uniform && !(p1 > p0)) r.fail(v, self + ": high must be greater than low");
      if (!uniform && !(p1 > 0)) r.fail(v[1], self + ": sd must be > 0");
      a.rows = {{p0, p1}};
      break;
    }
    case AxisKind::disc: {
      if (!v.IsSequence() || v.size() != 3) r.fail(v, self + " must be [centre 1, centre 2, radius]");
      const double c1 = r.number(v[0], self + " centre 1"), c2 = r.number(v[1], self + " centre 2");
      const double radius = r.number(v[2], self + " radius");
      if (!(radius > 0)) r.fail(v[2], self + ": radius must be > 0");
      a.rows = {{c1, c2, radius}};
      break;
    }
    case AxisKind::cases:
      break;
  }
  return a;
}

MetricSpec readMetric(const YamlReader& r, const YAML::Node& n, std::size_t index) {
  const std::string what = "metrics[" + std::to_string(index) + "]";
  r.expectMap(n, what);
  std::set<std::string> allowed = {"name"};
  for (const auto& kv : kMetricKinds) allowed.insert(kv.first);
  r.onlyKeys(n, what, allowed);
  MetricSpec m;
  m.where = r.at(n);
  m.name = r.text(r.required(n, "name", what), what + ".name");
  if (!identifier(m.name))
    r.fail(n["name"], what + ": metric name '" + m.name + "' must be letters, digits and '_' and not start with a digit");
  if (kTableColumns.count(m.name))
    r.fail(n["name"], what + ": metric name '" + m.name + "' is a column of the results table (case, status, message, wall_time)");
  std::string kindKey;
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    if (key == "name") continue;
    if (!kindKey.empty()) r.fail(kv.first, what + ": both '" + kindKey + "' and '" + key + "' (a metric is one of them)");
    kindKey = key;
  }
  if (kindKey.empty()) r.fail(n, what + ": no reduction (give one of: max, min, max_abs, final, mean, rms, integral)");
  m.kind = kMetricKinds.at(kindKey);
  m.target = r.text(n[kindKey], what + "." + kindKey);
  const auto dot = m.target.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == m.target.size())
    r.fail(n[kindKey], what + "." + kindKey + ": '" + m.target + "' is not of the form component.variable or component.port");
  return m;
}

Sweep readSweep(const YamlReader& r, const YAML::Node& root, const std::filesystem::path& file) {
  if (!root.IsMap()) throw HostError(file.string() + ":1: a sweep file must be a mapping with keys scenario, vary, metrics, ...");
  r.onlyKeys(root, "sweep", {"scenario", "stop", "vary", "samples", "seed", "metrics", "keep", "output"});
  Sweep s;
  s.file = file;
  const YAML::Node scenario = r.required(root, "scenario", "sweep");
  s.scenario = r.text(scenario, "scenario");
  if (s.scenario.is_relative()) s.scenario = file.parent_path() / s.scenario;
  s.scenarioWhere = r.at(scenario);
  if (const YAML::Node stop = root["stop"]) {
    r.number(stop, "stop");
    s.stop = stop.Scalar();
    s.stopWhere = r.at(stop);
  }
  const YAML::Node vary = r.required(root, "vary", "sweep");
  r.expectSequence(vary, "vary");
  if (vary.size() == 0) r.fail(vary, "vary: no axis (a sweep varies at least one parameter)");
  std::map<std::string, std::string> varied;  // parameter -> where
  bool random = false;
  for (std::size_t i = 0; i < vary.size(); ++i) {
    SweepAxis a = readAxis(r, vary[i], i, file);
    for (const auto& p : a.parameters) {
      if (auto it = varied.find(p); it != varied.end())
        r.fail(vary[i], "vary[" + std::to_string(i) + "]: parameter '" + p + "' is varied twice (also at " + it->second + ")");
      varied.emplace(p, a.where);
    }
    random = random || a.random();
    s.axes.push_back(std::move(a));
  }
  if (const YAML::Node samples = root["samples"]) {
    const double n = r.number(samples, "samples");
    if (n < 1 || n > 1e7 || n != std::floor(n)) r.fail(samples, "samples must be a whole number from 1 to 10000000");
    if (!random) r.fail(samples, "samples: no axis is random (uniform, normal or disc), so there is nothing to sample");
    s.samples = static_cast<std::size_t>(n);
  } else if (random) {
    r.fail(vary, "vary: a random axis (uniform, normal or disc) needs 'samples', the number of random draws");
  }
  if (const YAML::Node seed = root["seed"]) {
    const double v = r.number(seed, "seed");
    if (v < 0 || v > 9007199254740992.0 || v != std::floor(v)) r.fail(seed, "seed must be a whole number from 0 to 2^53");
    if (!random) r.fail(seed, "seed: no axis is random (uniform, normal or disc), so nothing is drawn");
    s.seed = static_cast<std::uint64_t>(v);
  }
  if (const YAML::Node metrics = root["metrics"]) {
    r.expectSequence(metrics, "metrics");
    std::map<std::string, std::string> names;
    for (std::size_t i = 0; i < metrics.size(); ++i) {
      MetricSpec m = readMetric(r, metrics[i], i);
      if (auto it = names.find(m.name); it != names.end())
        r.fail(metrics[i]["name"], "duplicate metric name '" + m.name + "' (first defined at " + it->second + ")");
      if (varied.count(m.name)) r.fail(metrics[i]["name"], "metric name '" + m.name + "' is also a varied parameter");
      names.emplace(m.name, m.where);
      s.metrics.push_back(std::move(m));
    }
  }
  if (const YAML::Node keep = root["keep"]) {
    const std::string k = r.text(keep, "keep");
    if (k != "metrics" && k != "all") r.fail(keep, "keep must be 'metrics' or 'all', got '" + k + "'");
    s.keep = k == "all" ? Keep::all : Keep::metrics;
  }
  if (s.metrics.empty() && s.keep == Keep::metrics)
    r.fail(root, "sweep: no metrics and keep: metrics would keep nothing (add metrics, or keep: all)");
  if (const YAML::Node output = root["output"]) s.output = r.text(output, "output");
  else s.output = file.stem().string() + ".h5";
  return s;
}

// Uniform in [0, 1) from the top 53 bits of one draw: the same on every platform (the engine's
// outputs are fixed by the C++ standard, the library's distributions are not).
double unit(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }

// Box-Muller: two draws per value (the cosine branch only, so one value uses a fixed number of draws).
double standardNormal(std::mt19937_64& engine) {
  const double u1 = 1.0 - unit(engine);  // (0, 1]: log is finite
  const double u2 = unit(engine);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace

Sweep parseSweep(const std::string& text, const std::filesystem::path& fileName) {
  const YAML::Node root = loadStrictYaml(text, fileName.string());
  try {
    Sweep s = readSweep(YamlReader(fileName.string()), root, fileName);
    s.text = text;
    return s;
  } catch (const YAML::Exception& e) {
    throw HostError(fileName.string() + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

Sweep loadSweep(const std::filesystem::path& file) { return parseSweep(readYamlFile(file, "sweep file"), file); }

const char* toString(MetricKind kind) noexcept {
  for (const auto& [name, k] : kMetricKinds)
    if (k == kind) return name.c_str();
  return "?";
}

std::vector<std::string> sweepParameters(const Sweep& sweep) {
  std::vector<std::string> names;
  for (const auto& a : sweep.axes) names.insert(names.end(), a.parameters.begin(), a.parameters.end());
  return names;
}

std::vector<SweepCase> expandCases(const Sweep& sweep) {
  std::size_t width = 0, points = 1;
  for (const auto& a : sweep.axes) {
    width += a.parameters.size();
    if (!a.random()) points *= a.rows.size();
  }
  const std::size_t samples = std::max<std::size_t>(sweep.samples, 1);
  if (points * samples > 10'000'000) throw HostError(sweep.file.string() + ": the sweep has more than 10000000 cases");
  // samples x (random axes): drawn in sample order, axis by axis.
  std::mt19937_64 engine(sweep.seed);
  std::vector<std::vector<double>> draws(samples);
  if (sweep.samples > 0)
    for (auto& d : draws)
      for (const auto& a : sweep.axes) {
        if (a.kind == AxisKind::uniform) d.push_back(a.rows[0][0] + (a.rows[0][1] - a.rows[0][0]) * unit(engine));
        if (a.kind == AxisKind::normal) d.push_back(a.rows[0][0] + a.rows[0][1] * standardNormal(engine));
        if (a.kind == AxisKind::disc) {  // uniform in area: radius R sqrt(u), angle 2 pi u'
          const double radius = a.rows[0][2] * std::sqrt(unit(engine)), angle = 2.0 * M_PI * unit(engine);
          d.push_back(a.rows[0][0] + radius * std::cos(angle));
          d.push_back(a.rows[0][1] + radius * std::sin(angle));
        }
      }
  std::vector<SweepCase> cases;
  cases.reserve(points * samples);
  for (std::size_t p = 0; p < points; ++p) {
    // Grid coordinates of point p, the last grid axis fastest.
    std::vector<std::size_t> index(sweep.axes.size(), 0);
    std::size_t rest = p;
    for (std::size_t k = sweep.axes.size(); k-- > 0;) {
      if (sweep.axes[k].random()) continue;
      index[k] = rest % sweep.axes[k].rows.size();
      rest /= sweep.axes[k].rows.size();
    }
    for (std::size_t s = 0; s < samples; ++s) {
      SweepCase c{cases.size(), {}};
      c.values.reserve(width);
      std::size_t r = 0;
      for (std::size_t k = 0; k < sweep.axes.size(); ++k) {
        const SweepAxis& a = sweep.axes[k];
        if (a.random())
          for (std::size_t n = 0; n < a.parameters.size(); ++n) c.values.push_back(draws[s][r++]);
        else c.values.insert(c.values.end(), a.rows[index[k]].begin(), a.rows[index[k]].end());
      }
      cases.push_back(std::move(c));
    }
  }
  return cases;
}

std::vector<std::string> caseAssignments(const Sweep& sweep, const SweepCase& c) {
  const std::vector<std::string> names = sweepParameters(sweep);
  std::vector<std::string> out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    std::ostringstream os;
    os.precision(17);
    os << names[k] << "=" << c.values[k];
    out.push_back(os.str());
  }
  return out;
}

}  // namespace mechsim::host
