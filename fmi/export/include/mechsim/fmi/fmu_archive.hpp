#pragma once
// Writes an FMU (a zip archive, deflated entries) with libzip.
#include <filesystem>
#include <string>
#include <vector>

namespace mechsim::fmi {

struct ArchiveEntry {
  std::string name;                 // path inside the archive, '/' separated
  std::string text;                 // contents, when `file` is empty
  std::filesystem::path file;       // a file to copy in
};

// Replaces `output`. Throws std::runtime_error naming the archive or the entry that failed.
void writeArchive(const std::filesystem::path& output, const std::vector<ArchiveEntry>& entries);

}  // namespace mechsim::fmi
