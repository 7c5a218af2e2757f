#include "mechsim/fmi/manifest.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace mechsim::fmi {

std::string formatManifest(const FmuManifest& m) {
  std::ostringstream os;
  os << "kind " << m.kind << "\n";
  for (const auto& l : m.libraries) os << "library " << l << "\n";
  os << "plugin " << m.plugin << "\n";
  for (const auto& p : m.parameters) {
    char value[64];
    std::snprintf(value, sizeof value, "%a", p.value);  // hex float: read back bit for bit
    os << "parameter " << p.valueRef << " " << value << "\n";
  }
  return os.str();
}

FmuManifest parseManifest(const std::string& text) {
  FmuManifest m;
  std::istringstream lines(text);
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    if (line.empty()) continue;
    const auto space = line.find(' ');
    const std::string key = line.substr(0, space);
    const std::string rest = space == std::string::npos ? "" : line.substr(space + 1);
    auto fail = [&](const std::string& why) {
      throw std::runtime_error("manifest line " + std::to_string(number) + " ('" + line + "'): " + why);
    };
    if (rest.empty()) fail("no value");
    if (key == "kind") {
      m.kind = rest;
    } else if (key == "plugin") {
      m.plugin = rest;
    } else if (key == "library") {
      m.libraries.push_back(rest);
    } else if (key == "parameter") {
      const char* begin = rest.c_str();
      char* end = nullptr;
      errno = 0;
      const unsigned long ref = std::strtoul(begin, &end, 10);
      if (end == begin || *end != ' ' || errno != 0 || ref > 0xFFFFFFFFul) fail("bad value reference");
      char* valueEnd = nullptr;
      const double value = std::strtod(end + 1, &valueEnd);
      if (valueEnd == end + 1 || *valueEnd != '\0' || !std::isfinite(value)) fail("bad value");
      m.parameters.push_back({static_cast<ValueRef>(ref), value});
    } else {
      fail("unknown key '" + key + "'");
    }
  }
  if (m.kind.empty()) throw std::runtime_error("manifest names no kind");
  if (m.plugin.empty()) throw std::runtime_error("manifest names no plugin");
  return m;
}

}  // namespace mechsim::fmi
