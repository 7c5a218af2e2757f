#include "resource_location.hpp"

#include <dlfcn.h>

#include <cctype>
#include <stdexcept>

namespace mechsim::fmi {

namespace {

std::string withSlash(std::string folder) {
  if (folder.empty() || folder.back() != '/') folder += '/';
  return folder;
}

// file:///a%20b/ -> /a b/ (RFC 8089: an empty authority or "localhost").
std::string pathOfFileUri(const std::string& uri) {
  std::string rest;
  if (uri.rfind("file:///", 0) == 0) rest = uri.substr(7);
  else if (uri.rfind("file://localhost/", 0) == 0) rest = uri.substr(16);
  else if (uri.rfind("file:/", 0) == 0) rest = uri.substr(5);
  else throw std::runtime_error("fmuResourceLocation '" + uri + "' is not a local file URI");
  std::string path;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (rest[i] == '%' && i + 2 < rest.size() && std::isxdigit(static_cast<unsigned char>(rest[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(rest[i + 2]))) {
      path += static_cast<char>(std::stoi(rest.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      path += rest[i];
    }
  }
  return path;
}

}  // namespace

std::string resourceFolder(const char* given, bool isUri) {
  if (given != nullptr && *given != '\0') return withSlash(isUri ? pathOfFileUri(given) : std::string(given));
  Dl_info self{};
  if (dladdr(reinterpret_cast<void*>(&resourceFolder), &self) == 0 || self.dli_fname == nullptr)
    throw std::runtime_error("no resource location given and the FMU binary cannot find its own file");
  const std::string binary = self.dli_fname;
  const auto platform = binary.rfind('/', binary.rfind('/') - 1);  // .../binaries/<platform>/<id>.so
  const auto binaries = platform == std::string::npos ? std::string::npos : binary.rfind('/', platform - 1);
  if (binaries == std::string::npos) throw std::runtime_error("FMU binary '" + binary + "' is not under binaries/<platform>/");
  return binary.substr(0, binaries) + "/resources/";
}

}  // namespace mechsim::fmi
