#include "yaml_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace mechsim::host {

bool parseDouble(const std::string& s, double& value) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(s.c_str(), &end);
  return errno == 0 && end == s.c_str() + s.size() && std::isfinite(value);
}

std::string readYamlFile(const std::filesystem::path& file, const std::string& what) {
  // Not /dev/zero, a pipe or a folder: a regular file of a size a scenario or a sweep file can have.
  constexpr std::uintmax_t kMaxYamlBytes = 16u << 20;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw HostError(what + " '" + file.string() + "' " +
                    (std::filesystem::exists(file, ec) ? "is not a regular file" : "does not exist"));
  if (const std::uintmax_t size = std::filesystem::file_size(file, ec); !ec && size > kMaxYamlBytes)
    throw HostError(what + " '" + file.string() + "' has " + std::to_string(size) +
                    " bytes, more than the 16 MiB it may have");
  std::ifstream in(file);
  if (!in) throw HostError(what + " '" + file.string() + "' cannot be opened");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace mechsim::host
