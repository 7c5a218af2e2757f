// mechsim_check_references ROOT [--exclude FOLDER]...: prints every broken reference to the
// repository's documents as file:line: message (reference_check.hpp) and exits 1 if there is one.
#include <exception>
#include <filesystem>
#include <iostream>

#include "reference_check.hpp"

int main(int argc, char** argv) {
  const std::string usage = std::string("usage: ") + argv[0] + " ROOT [--exclude FOLDER]...\n";
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    (argc < 2 ? std::cerr : std::cout) << usage;
    return argc < 2 ? 2 : 0;
  }
  if (!std::filesystem::is_directory(argv[1])) {
    std::cerr << "'" << argv[1] << "' is not a folder\n" << usage;
    return 2;
  }
  std::vector<std::string> excluded;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg != "--exclude" || i + 1 == argc) {
      std::cerr << "unexpected argument '" << arg << "' (expected --exclude FOLDER)\n";
      return 2;
    }
    excluded.push_back(argv[++i]);
  }
  try {
    const auto problems = mechsim::docs::checkReferences(argv[1], excluded);
    for (const auto& p : problems) std::cout << p.file << ':' << p.line << ": " << p.message << '\n';
    const auto files = mechsim::docs::textFiles(argv[1], excluded).size();
    std::cout << files << " files checked, " << problems.size() << " broken references\n";
    return problems.empty() ? 0 : 1;
  } catch (const std::exception& e) {  // an unreadable file or folder
    std::cerr << argv[0] << ": " << e.what() << '\n';
    return 2;
  }
}
