#pragma once
// A private folder (mode 0700, mkdtemp under the system's temporary directory, i.e. $TMPDIR or /tmp)
// that is removed with everything in it when the object is destroyed: an imported FMU is unzipped into
// one, so its files are gone when the run ends, also after a failure.
#include <filesystem>

namespace mechsim::fmi {

class TemporaryFolder {
 public:
  // Creates "<temp>/mechsim-fmu-XXXXXX"; throws FmuError if it cannot.
  TemporaryFolder();
  ~TemporaryFolder();
  TemporaryFolder(TemporaryFolder&& other) noexcept;
  TemporaryFolder& operator=(TemporaryFolder&&) = delete;
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;  // empty once moved from
};

}  // namespace mechsim::fmi
