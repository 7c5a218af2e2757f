// The reference checker on the fixture tree in fixtures/: every valid form resolves, and each
// broken reference is reported once, with its file, line and what is wrong.
#include <gtest/gtest.h>

#include <fstream>

#include "reference_check.hpp"

namespace {

namespace fs = std::filesystem;
using mechsim::docs::checkReferences;
using mechsim::docs::Problem;

const fs::path kFixtures = MECHSIM_DOCS_FIXTURES;

std::vector<std::string> describe(const std::vector<Problem>& problems) {
  std::vector<std::string> out;
  for (const auto& p : problems) out.push_back(p.file + ":" + std::to_string(p.line) + ": " + p.message);
  return out;
}

TEST(DocReferences, HeadingsOutsideCodeBlocksAreTheSections) {
  EXPECT_EQ(mechsim::docs::sectionNumbers(kFixtures / "docs/guide.md"),
            (std::vector<std::string>{"1", "1.2", "10", "10.3.1"}));
}

TEST(DocReferences, BuildTreesHiddenAndExcludedFoldersAreNotScanned) {
  std::vector<std::string> names;
  for (const auto& f : mechsim::docs::textFiles(kFixtures, {"b"}))
    names.push_back(f.lexically_relative(kFixtures).generic_string());
  EXPECT_EQ(names, (std::vector<std::string>{"a/notes.md", "broken.cpp", "docs/guide.md", "good.cpp"}));
}

TEST(DocReferences, EveryBrokenReferenceIsReportedWithFileAndLine) {
  const std::string s = "\xC2\xA7";
  EXPECT_EQ(describe(checkReferences(kFixtures, {})),
            (std::vector<std::string>{
                "broken.cpp:1: docs/guide.md has no section " + s + "4",
                "broken.cpp:2: document 'missing.md' does not exist",
                "broken.cpp:3: 'spec " + s + "' names no document: write <document>.md " + s + "N",
                "broken.cpp:4: docs/guide.md has no section " + s + "1.5",
                "broken.cpp:5: document 'notes.md' is ambiguous (2 files have that name): give its path from the "
                "repository root",
                "broken.cpp:6: docs/guide.md has no section " + s + "3",
                "broken.cpp:7: 'ARCHITECTURE " + s + "' names no document: write <document>.md " + s + "N",
                "broken.cpp:7: 'spec 9' names no document: write <document>.md " + s + "N",
                "broken.cpp:7: 'spec V1' names no document: write <document>.md " + s + "N",
            }));
}

// Written at run time (and the expected texts split), so that no tracked file holds them.
TEST(DocReferences, PathsOutsideTheRepositoryAndIssueNumbersAreRefused) {
  const fs::path copy = fs::temp_directory_path() / "mechsim_reference_check_outside";
  fs::remove_all(copy);
  fs::create_directories(copy);
  const std::string beside = copy.parent_path().generic_string() + "/other";
  fs::create_directories(copy / "docs");
  {
    std::ofstream out(copy / "readme.md");
    out << "See ../" << "shared/docs for the design.\n"
        << "Fixed in iss" << "ue 12.\n"
        << "Data in " << beside << "/x.csv and " << copy.generic_string() << "/docs (inside).\n";
    std::ofstream doc(copy / "docs" / "guide.md");
    doc << "Back to ../readme.md (inside), up to ../../elsewhere (outside).\n";
  }
  EXPECT_EQ(describe(checkReferences(copy, {})),
            (std::vector<std::string>{"docs/guide.md:1: '../../elsewhere' points outside the repository",
                                      "readme.md:1: '../" "shared' points outside the repository",
                                      "readme.md:2: 'iss" "ue 12': say what, not which issue",
                                      "readme.md:3: '" + beside + "/x.csv' points outside the repository"}));
  fs::remove_all(copy);
}

}  // namespace
