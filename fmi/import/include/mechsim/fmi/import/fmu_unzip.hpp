#pragma once
// Unzipping an FMU (libzip) into a folder.
#include <filesystem>

namespace mechsim::fmi {

// Extracts every entry of `fmu` under `folder`; throws FmuError naming the file if it is not a zip
// archive, an entry cannot be read or would land outside `folder`, or there is no
// modelDescription.xml at the archive's root.
void unzipFmu(const std::filesystem::path& fmu, const std::filesystem::path& folder);

}  // namespace mechsim::fmi
