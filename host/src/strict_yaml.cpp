#include "strict_yaml.hpp"

#include <yaml-cpp/eventhandler.h>

#include <map>
#include <sstream>
#include <vector>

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

// Far beyond any scenario (they nest 3 levels), far below what overflows yaml-cpp's recursive parser
// or the checks below.
constexpr int kMaxDepth = 64;
// Values visited by check(), aliases counted each time they are used: a few aliases of aliases can
// otherwise stand for more values than any loop can visit.
constexpr long kMaxValues = 1000000;

// Counts the documents of a text and bounds its nesting, before any node is built, so the parser
// never recurses deeper than kMaxDepth. It also notices yaml-cpp 0.7's endless loop on a stray ','
// (jbeder/yaml-cpp#1040): the parser reports an empty document at the same place again and again.
class DocumentScan : public YAML::EventHandler {
 public:
  explicit DocumentScan(const std::string& fileName) : fileName_(fileName) {}
  const std::vector<YAML::Mark>& documentStarts() const noexcept { return starts_; }

  void OnDocumentStart(const YAML::Mark& m) override { starts_.push_back(m); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    enter(m);
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    enter(m);
  }
  void OnMapEnd() override { --depth_; }

 private:
  void enter(const YAML::Mark& m) {
    if (++depth_ > kMaxDepth)
      throw HostError(line(fileName_, m) + ": values nested more than " + std::to_string(kMaxDepth) + " levels deep");
  }
  const std::string& fileName_;
  std::vector<YAML::Mark> starts_;
  int depth_ = 0;
};

// Throws HostError for a second document, a stalled parse, or nesting beyond kMaxDepth.
void scanDocuments(const std::string& text, const std::string& fileName) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentScan scan(fileName);
  // A third document is only read to tell a stalled parse at the second from a real second document.
  while (scan.documentStarts().size() < 3 && parser.HandleNextDocument(scan)) {
    const auto& starts = scan.documentStarts();
    const std::size_t n = starts.size();
    if (n >= 2 && starts[n - 1].pos == starts[n - 2].pos) {
      const auto pos = static_cast<std::size_t>(starts[n - 1].pos);
      throw HostError(line(fileName, starts[n - 1]) + ": YAML syntax error: no value can start with '" +
                      (pos < text.size() ? std::string(1, text[pos]) : std::string("end of file")) + "'");
    }
  }
  if (scan.documentStarts().size() > 1)
    throw HostError(line(fileName, scan.documentStarts()[1]) +
                    ": a second YAML document starts here; a scenario file holds one");
}

// `depth` bounds the recursion again here: an alias inside its own anchor (`&a [*a]`) makes a cycle
// that the event scan cannot see.
void check(const YAML::Node& n, const std::string& text, const std::string& fileName, long& visited, int depth) {
  if (depth > kMaxDepth)
    throw HostError(line(fileName, n.Mark()) + ": values nested more than " + std::to_string(kMaxDepth) +
                    " levels deep (an alias inside its own anchor?)");
  if (++visited > kMaxValues)
    throw HostError(fileName + ": more than " + std::to_string(kMaxValues) +
                    " values once aliases are expanded; a scenario needs far fewer");
  if (n.IsScalar()) {
    const auto pos = static_cast<std::size_t>(n.Mark().pos);
    if (n.Tag() == "!" && pos < text.size() && (text[pos] == '\'' || text[pos] == '"') && !closed(text, pos))
      throw HostError(line(fileName, n.Mark()) + ": quoted value without its closing " +
                      std::string(1, text[pos]) + " before the end of the file");
  } else if (n.IsSequence()) {
    for (const YAML::Node& element : n) check(element, text, fileName, visited, depth + 1);
  } else if (n.IsMap()) {
    std::map<std::string, int> firstLine;  // key -> its line
    for (const auto& entry : n) {
      check(entry.first, text, fileName, visited, depth + 1);
      check(entry.second, text, fileName, visited, depth + 1);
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
  YAML::Node root;
  try {
    scanDocuments(text, fileName);
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw HostError(fileName + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  long visited = 0;
  check(root, text, fileName, visited, 0);
  return root;
}

}  // namespace mechsim::host
