#pragma once
// Checks shared by the readers of the host's YAML files (scenarios, sweep files): the shapes of
// nodes, the allowed keys, strings and finite numbers, each refusal a HostError naming file:line.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>
#include <string>

#include "mechsim/host/error.hpp"

namespace mechsim::host {

// Parses a whole string as a finite double; false otherwise.
bool parseDouble(const std::string& s, double& value);

// The text of a YAML file; `what` names it in errors ("scenario file"). Refuses what is not a
// regular file of at most 16 MiB (not /dev/zero, a pipe or a folder).
std::string readYamlFile(const std::filesystem::path& file, const std::string& what);

// Reads a YAML document (a scenario, a sweep file); every message starts with "file:line:".
class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  std::string at(const YAML::Node& n) const { return file_ + ":" + std::to_string(n.Mark().line + 1); }
  std::string at(const YAML::Mark& m) const { return file_ + ":" + std::to_string(m.line + 1); }

  [[noreturn]] void fail(const YAML::Node& n, const std::string& what) const {
    throw HostError(at(n) + ": " + what);
  }

  void expectMap(const YAML::Node& n, const std::string& what) const {
    if (!n.IsMap()) fail(n, what + " must be a mapping of keys to values");
  }
  void expectSequence(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence()) fail(n, what + " must be a list (YAML sequence)");
  }

  // Refuses keys other than `allowed`, so that a misspelt key is not silently ignored.
  void onlyKeys(const YAML::Node& map, const std::string& what, const std::set<std::string>& allowed) const {
    for (const auto& kv : map) {
      const std::string key = kv.first.Scalar();
      if (allowed.count(key) == 0) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, what + ": unknown key '" + key + "' (expected one of: " + list + ")");
      }
    }
  }

  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& what) const {
    YAML::Node n = map[key];
    if (!n) fail(map, what + ": missing key '" + key + "'");
    return n;
  }

  std::string text(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, what + " must be a non-empty string");
    return n.Scalar();
  }

  double number(const YAML::Node& n, const std::string& what) const {
    double value = 0.0;
    if (!n.IsScalar() || !parseDouble(n.Scalar(), value))
      fail(n, what + " must be a finite number, got '" + (n.IsScalar() ? n.Scalar() : std::string("a collection")) + "'");
    return value;
  }

 private:
  std::string file_;
};

}  // namespace mechsim::host
