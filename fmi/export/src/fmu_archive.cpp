#include "mechsim/fmi/fmu_archive.hpp"

#include <zip.h>

#include <stdexcept>

namespace mechsim::fmi {

namespace {

[[noreturn]] void fail(const std::filesystem::path& output, const std::string& what, zip_t* archive) {
  const std::string reason = archive ? zip_strerror(archive) : "";
  if (archive) zip_discard(archive);
  throw std::runtime_error("cannot write FMU '" + output.string() + "': " + what + (reason.empty() ? "" : ": " + reason));
}

}  // namespace

void writeArchive(const std::filesystem::path& output, const std::vector<ArchiveEntry>& entries) {
  int code = 0;
  zip_t* archive = zip_open(output.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
  if (archive == nullptr) {
    zip_error_t error;
    zip_error_init_with_code(&error, code);
    const std::string reason = zip_error_strerror(&error);
    zip_error_fini(&error);
    fail(output, reason, nullptr);
  }
  for (const auto& e : entries) {
    // The text stays alive in `entries` until zip_close, which reads the sources (length -1: whole file).
    zip_source_t* source = e.file.empty() ? zip_source_buffer(archive, e.text.data(), e.text.size(), 0)
                                          : zip_source_file(archive, e.file.c_str(), 0, -1);
    if (source == nullptr) fail(output, "entry '" + e.name + "'", archive);
    const zip_int64_t index = zip_file_add(archive, e.name.c_str(), source, ZIP_FL_ENC_UTF_8);
    if (index < 0) {
      zip_source_free(source);
      fail(output, "entry '" + e.name + "'", archive);
    }
    if (zip_set_file_compression(archive, static_cast<zip_uint64_t>(index), ZIP_CM_DEFLATE, 0) != 0)
      fail(output, "compression of '" + e.name + "'", archive);
  }
  if (zip_close(archive) != 0) fail(output, "closing the archive", archive);
}

}  // namespace mechsim::fmi
