#include "strict_yaml.hpp"

#include <map>

#include "mechsim/host/error.hpp"

namespace mechsim::host {

namespace {

std::string line(const std::string& fileName, const YAML::Mark& m) {
  return fileName + ":" + std::to_string(m.line + 1);
}

// Whether the quoted scalar whose opening quote is at text[open] is closed before the end.
bool closed(const std::string& text, std::size_t open) {
  const char quote = text[open];
  for (std::size_t i = open + 1; i < text.size(); ++i) {
    if (quote == '"' && text[i] == '\\') {
      ++i;  // an escaped character
    } else if (text[i] == quote) {
      if (quote == '\'' && i + 1 < text.size() && text[i + 1] == '\'') ++i;  // '' is a quote inside
      else return true;
    }
  }
  return false;
}

void check(const YAML::Node& n, const std::string& text, const std::string& fileName) {
  if (n.IsScalar()) {
    const auto pos = static_cast<std::size_t>(n.Mark().pos);
    if (n.Tag() == "!" && pos < text.size() && (text[pos] == '\'' || text[pos] == '"') && !closed(text, pos))
      throw HostError(line(fileName, n.Mark()) + ": quoted value without its closing " +
                      std::string(1, text[pos]) + " before the end of the file");
  } else if (n.IsSequence()) {
    for (const YAML::Node& element : n) check(element, text, fileName);
  } else if (n.IsMap()) {
    std::map<std::string, int> firstLine;  // key -> its line
    for (const auto& entry : n) {
      check(entry.first, text, fileName);
      check(entry.second, text, fileName);
      if (!entry.first.IsScalar()) continue;  // the scenario reader refuses such keys itself
      const std::string key = entry.first.Scalar();
      const auto [it, inserted] = firstLine.emplace(key, entry.first.Mark().line + 1);
      if (!inserted)
        throw HostError(line(fileName, entry.first.Mark()) + ": duplicate key '" + key + "' (first at line " +
                        std::to_string(it->second) + ")");
    }
  }
}

}  // namespace

YAML::Node loadStrictYaml(const std::string& text, const std::string& fileName) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    throw HostError(fileName + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  if (documents.size() > 1) {
    const YAML::Mark m = documents[1].Mark();
    throw HostError((m.is_null() ? fileName : line(fileName, m)) +
                    ": a second YAML document (after '---'); a scenario file holds one");
  }
  const YAML::Node root = documents.empty() ? YAML::Node() : documents[0];
  check(root, text, fileName);
  return root;
}

}  // namespace mechsim::host
