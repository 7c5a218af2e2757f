#include "mechsim/fmi/manifest.hpp"

#include <cerrno>
#include <charconv>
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
    os << "parameter " << p.valueRef << " ";
    if (const double* x = std::get_if<double>(&p.value)) {
      char value[64];
      std::snprintf(value, sizeof value, "%a", *x);  // hex float: read back bit for bit
      os << "f " << value;
    } else if (const std::int64_t* n = std::get_if<std::int64_t>(&p.value)) {
      os << "i " << *n;
    } else if (const bool* b = std::get_if<bool>(&p.value)) {
      os << "b " << (*b ? "true" : "false");
    } else {
      const std::string& text = std::get<std::string>(p.value);
      if (text.find('\n') != std::string::npos) throw std::runtime_error("a String parameter value holds a line break");
      os << "s " << text;
    }
    os << "\n";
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
      const std::string tag = rest.substr(static_cast<std::size_t>(end + 1 - begin), 1);
      const std::size_t at = static_cast<std::size_t>(end + 1 - begin) + 2;
      if (rest.size() < at || rest[at - 1] != ' ') fail("expected a type tag (f, i, b, s) and a value");
      const std::string valueText = rest.substr(at);
      Value value;
      if (tag == "f") {
        char* valueEnd = nullptr;
        const double x = std::strtod(valueText.c_str(), &valueEnd);
        if (valueText.empty() || *valueEnd != '\0' || !std::isfinite(x)) fail("bad value");
        value = x;
      } else if (tag == "i") {
        std::int64_t n = 0;
        const auto [e, error] = std::from_chars(valueText.data(), valueText.data() + valueText.size(), n);
        if (valueText.empty() || error != std::errc() || e != valueText.data() + valueText.size()) fail("bad value");
        value = n;
      } else if (tag == "b") {
        if (valueText != "true" && valueText != "false") fail("bad value");
        value = valueText == "true";
      } else if (tag == "s") {
        value = valueText;
      } else {
        fail("unknown type tag '" + tag + "'");
      }
      m.parameters.push_back({static_cast<ValueRef>(ref), std::move(value)});
    } else {
      fail("unknown key '" + key + "'");
    }
  }
  if (m.kind.empty()) throw std::runtime_error("manifest names no kind");
  if (m.plugin.empty()) throw std::runtime_error("manifest names no plugin");
  return m;
}

}  // namespace mechsim::fmi
