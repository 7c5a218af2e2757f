#pragma once
// The repository's references to its own documents, checked. A reference is `<doc>.md §N[.M]`,
// optionally followed by more sections of the same document (`humanoid.md §8.2, §7 and §9.3`,
// `humanoid.md §11.1–11.3`, `humanoid.md §4–§5`). `<doc>` is a path from the repository root
// (`docs/mechanisms/rus6.md`) or a file name that is unique among the repository's .md files
// (`rus6.md`). The section must be a numbered Markdown heading of that document (`## 7.`,
// `### 7.7 …`). Also refused: a section sign after "spec" or "ARCHITECTURE" without a document
// name (or "spec" with a bare section number or test label), paths that lead outside the repository
// (a relative "../" path that climbs above the root, an absolute path into the folder beside it) and
// issue numbers.
#include <filesystem>
#include <string>
#include <vector>

namespace mechsim::docs {

struct Problem {
  std::string file;  // relative to the root
  int line = 0;      // 1-based
  std::string message;
};

// Every text file under `root` (sources, CMake, YAML, Markdown, scripts), except hidden folders,
// build trees (folders holding a CMakeCache.txt) and the `excluded` folders (relative to root).
std::vector<std::filesystem::path> textFiles(const std::filesystem::path& root,
                                             const std::vector<std::string>& excluded);

// The heading numbers of a Markdown document ("7", "7.7"), outside fenced code blocks.
std::vector<std::string> sectionNumbers(const std::filesystem::path& document);

// All problems in the files of textFiles(root, excluded), in file and line order.
std::vector<Problem> checkReferences(const std::filesystem::path& root, const std::vector<std::string>& excluded);

}  // namespace mechsim::docs
