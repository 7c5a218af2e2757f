#include "mechsim/fmi/import/fmu_unzip.hpp"

#include <zip.h>

#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "mechsim/fmi/import/fmu_error.hpp"

namespace mechsim::fmi {

namespace fs = std::filesystem;

namespace {

struct CloseEntry {
  void operator()(zip_file_t* f) const noexcept { zip_fclose(f); }
};

// "a/b/c" stays inside the folder; "/a", "../a" and "a/../../b" do not (a zip-slip entry).
bool staysInside(const std::string& name) {
  if (name.empty() || name.front() == '/') return false;
  int depth = 0;
  for (const auto& part : fs::path(name)) {
    if (part == "..") --depth;
    else if (part != "." && !part.empty()) ++depth;
    if (depth < 0) return false;
  }
  return true;
}

}  // namespace

void CloseZipArchive::operator()(zip_t* archive) const noexcept { zip_discard(archive); }

ZipArchive openFmuArchive(const fs::path& fmu) {
  int code = 0;
  ZipArchive archive(zip_open(fmu.c_str(), ZIP_RDONLY, &code));
  if (!archive) {
    zip_error_t error;
    zip_error_init_with_code(&error, code);
    const std::string reason = zip_error_strerror(&error);
    zip_error_fini(&error);
    throw FmuError("FMU '" + fmu.string() + "': not a zip archive (libzip: " + reason + "); an FMU is a zip file");
  }
  return archive;
}

void unzipFmu(const fs::path& fmu, const fs::path& folder) {
  const std::string self = "FMU '" + fmu.string() + "'";
  std::error_code ec;
  if (!fs::is_regular_file(fmu, ec)) throw FmuError(self + ": no such file");
  const ZipArchive archive = openFmuArchive(fmu);
  bool hasDescription = false;
  const zip_int64_t count = zip_get_num_entries(archive.get(), 0);
  std::vector<char> buffer(1 << 16);
  for (zip_uint64_t i = 0; i < static_cast<zip_uint64_t>(count); ++i) {
    const char* raw = zip_get_name(archive.get(), i, 0);
    const std::string name = raw ? raw : "";
    if (!staysInside(name)) throw FmuError(self + ": archive entry '" + name + "' would be written outside the FMU's folder");
    hasDescription = hasDescription || name == "modelDescription.xml";
    const fs::path target = folder / name;
    if (name.back() == '/') {
      fs::create_directories(target, ec);
      continue;
    }
    fs::create_directories(target.parent_path(), ec);
    std::unique_ptr<zip_file_t, CloseEntry> entry(zip_fopen_index(archive.get(), i, 0));
    if (!entry) throw FmuError(self + ": archive entry '" + name + "' cannot be read: " + zip_strerror(archive.get()));
    std::ofstream out(target, std::ios::binary);
    if (!out) throw FmuError(self + ": cannot write archive entry '" + name + "' to '" + target.string() + "'");
    for (zip_int64_t n; (n = zip_fread(entry.get(), buffer.data(), buffer.size())) != 0;) {
      if (n < 0) throw FmuError(self + ": archive entry '" + name + "' is corrupt: " + zip_file_strerror(entry.get()));
      out.write(buffer.data(), n);
    }
    if (!out) throw FmuError(self + ": cannot write archive entry '" + name + "' to '" + target.string() + "'");
  }
  if (!hasDescription) throw FmuError(self + ": no modelDescription.xml at the root of the archive");
}

}  // namespace mechsim::fmi
