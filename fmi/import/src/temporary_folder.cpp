#include "mechsim/fmi/import/temporary_folder.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <system_error>

#include "mechsim/fmi/import/fmu_error.hpp"

namespace mechsim::fmi {

TemporaryFolder::TemporaryFolder() {
  std::error_code ec;
  const std::filesystem::path base = std::filesystem::temp_directory_path(ec);
  if (ec) throw FmuError("cannot find the temporary directory to unzip an FMU into: " + ec.message());
  std::string name = (base / "mechsim-fmu-XXXXXX").string();
  if (mkdtemp(name.data()) == nullptr)
    throw FmuError("cannot create a folder '" + name + "' to unzip an FMU into: " + std::strerror(errno));
  path_ = name;
}

TemporaryFolder::TemporaryFolder(TemporaryFolder&& other) noexcept : path_(std::move(other.path_)) {
  other.path_.clear();
}

TemporaryFolder::~TemporaryFolder() {
  std::error_code ec;  // nothing to report from a destructor: a folder left behind is only litter
  if (!path_.empty()) std::filesystem::remove_all(path_, ec);
}

}  // namespace mechsim::fmi
