#pragma once
// Opening and unzipping an FMU (libzip).
#include <filesystem>
#include <memory>

struct zip;  // libzip's archive (zip_t)

namespace mechsim::fmi {

struct CloseZipArchive {
  void operator()(struct zip* archive) const noexcept;  // read-only: nothing to write back
};
using ZipArchive = std::unique_ptr<struct zip, CloseZipArchive>;

// `fmu` opened read-only; throws FmuError naming the file and libzip's reason if it is not a zip
// archive.
ZipArchive openFmuArchive(const std::filesystem::path& fmu);

// Extracts every entry of `fmu` under `folder`; throws FmuError naming the file if it is not a zip
// archive, an entry cannot be read or would land outside `folder`, or there is no
// modelDescription.xml at the archive's root.
void unzipFmu(const std::filesystem::path& fmu, const std::filesystem::path& folder);

}  // namespace mechsim::fmi
