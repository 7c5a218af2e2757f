#include "reference_check.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <set>

namespace mechsim::docs {
namespace fs = std::filesystem;

namespace {

const std::set<std::string> kTextExtensions = {".cpp", ".hpp", ".h",   ".md", ".yaml", ".yml",
                                               ".txt", ".cmake", ".in", ".sh", ".py"};

const std::string kSection = "\xC2\xA7";  // §, UTF-8

std::vector<std::string> lines(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The documents a reference can name: path from the root -> sections.
class Documents {
 public:
  Documents(const fs::path& root, const std::vector<fs::path>& files) : root_(root) {
    for (const auto& f : files)
      if (f.extension() == ".md") byName_[f.filename().string()].push_back(f.lexically_relative(root).generic_string());
  }

  // The document `name` refers to from `file`, or a reason why there is none.
  bool resolve(const std::string& name, const fs::path& file, std::string& path, std::string& why) const {
    if (name.find('/') != std::string::npos) {
      for (const fs::path& base : {root_, file.parent_path()}) {
        const fs::path p = (base / name).lexically_normal();
        if (fs::is_regular_file(p)) {
          path = p.lexically_relative(root_).generic_string();
          return true;
        }
      }
      why = "document '" + name + "' does not exist";
      return false;
    }
    const auto it = byName_.find(name);
    if (it == byName_.end()) {
      why = "document '" + name + "' does not exist";
      return false;
    }
    if (it->second.size() > 1) {
      why = "document '" + name + "' is ambiguous (" + std::to_string(it->second.size()) +
            " files have that name): give its path from the repository root";
      return false;
    }
    path = it->second.front();
    return true;
  }

  const std::set<std::string>& sections(const std::string& path) const {
    auto it = sections_.find(path);
    if (it == sections_.end()) {
      const auto numbers = sectionNumbers(root_ / path);
      it = sections_.emplace(path, std::set<std::string>(numbers.begin(), numbers.end())).first;
    }
    return it->second;
  }

 private:
  fs::path root_;
  std::map<std::string, std::vector<std::string>> byName_;
  mutable std::map<std::string, std::set<std::string>> sections_;
};

// `<doc>.md §N`, the document name possibly in backticks.
const std::regex kReference("([A-Za-z0-9_./-]+\\.md)`?\\s*" + kSection + "\\s*([0-9]+(\\.[0-9]+)*)");
// More sections of the same document right after it: ", §7", " and §9.3", "–11.3", "–§5".
const std::regex kListed("^\\s*(,|;|and|or)\\s*" + kSection + "\\s*([0-9]+(\\.[0-9]+)*)");
const std::regex kRange("^\\s*(\xE2\x80\x93|-)\\s*(" + kSection + ")?\\s*([0-9]+(\\.[0-9]+)*)");
// A section of some specification without the document's name.
const std::regex kUnnamed("(\\b[Ss]pec|ARCHITECTURE)\\s*(" + kSection + "|V?[0-9])");
// A relative path that climbs with "../" (checked against the root once resolved).
const std::regex kClimbing("(\\.\\./)+[A-Za-z0-9_.-]*");
const std::regex kIssue("\\b[Ii]ssues?\\s*#?[0-9]+");

void checkLine(const Documents& docs, const fs::path& root, const fs::path& file, int number,
               const std::string& line, std::vector<Problem>& problems) {
  const std::string where = file.lexically_relative(root).generic_string();
  auto report = [&](const std::string& message) { problems.push_back({where, number, message}); };
  if (line.find(kSection) != std::string::npos) {
    for (std::sregex_iterator it(line.begin(), line.end(), kReference), end; it != end; ++it) {
      const std::string name = (*it)[1].str();
      std::vector<std::string> wanted{(*it)[2].str()};
      auto rest = (*it)[0].second;
      for (std::smatch more;;) {
        if (std::regex_search(rest, line.cend(), more, kListed)) {
          wanted.push_back(more[2].str());
        } else if (std::regex_search(rest, line.cend(), more, kRange)) {
          wanted.push_back(more[3].str());
        } else {
          break;
        }
        rest = more[0].second;
      }
      std::string path, why;
      if (!docs.resolve(name, file, path, why)) {
        report(why);
        continue;
      }
      for (const auto& s : wanted)
        if (!docs.sections(path).count(s)) report(path + " has no section " + kSection + s);
    }
  }
  for (std::sregex_iterator it(line.begin(), line.end(), kUnnamed), end; it != end; ++it)
    report("'" + (*it)[0].str() + "' names no document: write <document>.md " + kSection + "N");
  for (std::sregex_iterator it(line.begin(), line.end(), kClimbing), end; it != end; ++it) {
    const fs::path target = (file.parent_path() / (*it)[0].str()).lexically_normal();
    if (target.lexically_relative(root).generic_string().rfind("..", 0) == 0)
      report("'" + (*it)[0].str() + "' points outside the repository");
  }
  // An absolute path into the folder that holds the repository, beside it.
  const std::string beside = root.parent_path().generic_string() + "/";
  for (auto at = line.find(beside); at != std::string::npos; at = line.find(beside, at + 1))
    if (line.compare(at + beside.size(), root.filename().string().size(), root.filename().string()) != 0)
      report("'" + line.substr(at, line.find_first_of(" \t\"'`),", at) - at) + "' points outside the repository");
  std::smatch m;
  if (std::regex_search(line, m, kIssue)) report("'" + m[0].str() + "': say what, not which issue");
}

bool isBuildTree(const fs::path& dir) { return fs::exists(dir / "CMakeCache.txt"); }

}  // namespace

std::vector<fs::path> textFiles(const fs::path& root, const std::vector<std::string>& excluded) {
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const fs::path& p = it->path();
    const std::string relative = p.lexically_relative(root).generic_string();
    if (it->is_directory()) {
      const bool skip = p.filename().string().front() == '.' || isBuildTree(p) ||
                        std::find(excluded.begin(), excluded.end(), relative) != excluded.end();
      if (skip) it.disable_recursion_pending();
    } else if (it->is_regular_file() && kTextExtensions.count(p.extension().string())) {
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> sectionNumbers(const fs::path& document) {
  static const std::regex heading("^#+\\s+([0-9]+(\\.[0-9]+)*)(\\.|\\s|$)");
  std::vector<std::string> numbers;
  bool fenced = false;
  for (const auto& line : lines(document)) {
    if (line.rfind("```", 0) == 0) fenced = !fenced;
    std::smatch m;
    if (!fenced && std::regex_search(line, m, heading)) numbers.push_back(m[1].str());
  }
  return numbers;
}

std::vector<Problem> checkReferences(const fs::path& given, const std::vector<std::string>& excluded) {
  const fs::path root = fs::weakly_canonical(given);  // its parent is the folder beside it
  const auto files = textFiles(root, excluded);
  const Documents docs(root, files);
  std::vector<Problem> problems;
  for (const auto& file : files) {
    const auto text = lines(file);
    for (std::size_t i = 0; i < text.size(); ++i) checkLine(docs, root, file, int(i) + 1, text[i], problems);
  }
  return problems;
}

}  // namespace mechsim::docs
