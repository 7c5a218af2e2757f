#pragma once
// YAML as a scenario file needs it, stricter than yaml-cpp's defaults: exactly one document, no
// duplicate keys at any level (yaml-cpp keeps the first silently) and no quoted scalar left open at
// the end of the text (yaml-cpp closes it there); and bounded, so that hostile text cannot exhaust the
// stack, the memory or the time: at most 64 levels of nesting and a million values with aliases
// expanded. Every refusal is a HostError naming file:line (or the file, for the value count).
#include <yaml-cpp/yaml.h>

#include <string>

namespace mechsim::host {

YAML::Node loadStrictYaml(const std::string& text, const std::string& fileName);

}  // namespace mechsim::host
